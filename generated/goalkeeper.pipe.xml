<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.GKTask" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="60.0" y="60.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="140.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="60.0" y="140.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="140.0" y="140.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="60.0" y="220.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="140.0" y="220.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="60.0" y="300.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="140.0" y="300.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="60.0" y="380.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="140.0" y="380.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="60.0" y="460.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="140.0" y="460.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="60.0" y="540.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="140.0" y="540.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="60.0" y="620.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="140.0" y="620.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="60.0" y="700.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="140.0" y="700.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="60.0" y="780.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="140.0" y="780.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="60.0" y="860.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="140.0" y="860.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="60.0" y="940.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="140.0" y="940.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="60.0" y="1020.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="140.0" y="1020.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="60.0" y="1100.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="140.0" y="1100.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="60.0" y="1180.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="140.0" y="1180.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="60.0" y="1260.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="140.0" y="1260.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="60.0" y="1340.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="140.0" y="1340.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="540.0" y="60.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="540.0" y="140.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="540.0" y="220.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="540.0" y="300.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="540.0" y="380.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="540.0" y="460.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.StopGK">
 <graphics><position x="540.0" y="540.0"/></graphics>
 <name><value>action.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKTask">
 <graphics><position x="1020.0" y="60.0"/></graphics>
 <name><value>task.GKTask</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.begin">
 <graphics><position x="1020.0" y="140.0"/></graphics>
 <name><value>GKTask.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="1020.0" y="220.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.end">
 <graphics><position x="1020.0" y="300.0"/></graphics>
 <name><value>GKTask.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.after.loop">
 <graphics><position x="1020.0" y="380.0"/></graphics>
 <name><value>GKTask.after.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.loop">
 <graphics><position x="1020.0" y="460.0"/></graphics>
 <name><value>GKTask.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="1020.0" y="540.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKDefend">
 <graphics><position x="1100.0" y="60.0"/></graphics>
 <name><value>task.GKDefend</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.begin">
 <graphics><position x="1020.0" y="620.0"/></graphics>
 <name><value>GKDefend.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.end">
 <graphics><position x="1020.0" y="700.0"/></graphics>
 <name><value>GKDefend.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.GKSeeBall.held">
 <graphics><position x="1020.0" y="780.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="1180.0" y="60.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="1020.0" y="860.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="1020.0" y="940.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="1020.0" y="1020.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="1020.0" y="1100.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="1020.0" y="1180.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="1260.0" y="60.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="1020.0" y="1260.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="1020.0" y="1340.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="1020.0" y="1420.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="1020.0" y="1500.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="1020.0" y="1580.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="1020.0" y="1660.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="1020.0" y="1740.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="1020.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="1020.0" y="1900.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="1020.0" y="1980.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="1100.0" y="140.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="1100.0" y="220.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="1100.0" y="300.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="1100.0" y="380.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="1100.0" y="460.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="1100.0" y="540.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="1100.0" y="620.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="1100.0" y="700.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="1100.0" y="780.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="1100.0" y="860.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="1100.0" y="940.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="1100.0" y="1020.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="1100.0" y="1100.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="1100.0" y="1180.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="1100.0" y="1260.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.Go2HomePosition.running">
 <graphics><position x="1100.0" y="1340.0"/></graphics>
 <name><value>GKDefend.Go2HomePosition.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.GKHasBall.held">
 <graphics><position x="1100.0" y="1420.0"/></graphics>
 <name><value>GKTask.when.GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.DistributeBall2Teammates">
 <graphics><position x="1340.0" y="60.0"/></graphics>
 <name><value>task.DistributeBall2Teammates</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.begin">
 <graphics><position x="1100.0" y="1500.0"/></graphics>
 <name><value>DistributeBall2Teammates.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.end">
 <graphics><position x="1100.0" y="1580.0"/></graphics>
 <name><value>DistributeBall2Teammates.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.KickBall.running">
 <graphics><position x="1100.0" y="1660.0"/></graphics>
 <name><value>DistributeBall2Teammates.KickBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKStop">
 <graphics><position x="1420.0" y="60.0"/></graphics>
 <name><value>task.GKStop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.begin">
 <graphics><position x="1100.0" y="1740.0"/></graphics>
 <name><value>GKStop.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.end">
 <graphics><position x="1100.0" y="1820.0"/></graphics>
 <name><value>GKStop.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.StopGK.running">
 <graphics><position x="1100.0" y="1900.0"/></graphics>
 <name><value>GKStop.StopGK.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="300.0" y="60.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="380.0" y="60.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="300.0" y="140.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="380.0" y="140.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="300.0" y="220.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="380.0" y="220.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="300.0" y="300.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="380.0" y="300.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="300.0" y="380.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="380.0" y="380.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="300.0" y="460.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="380.0" y="460.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="300.0" y="540.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="380.0" y="540.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="300.0" y="620.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="380.0" y="620.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="300.0" y="700.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="380.0" y="700.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="300.0" y="780.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="380.0" y="780.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="300.0" y="860.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="620.0" y="60.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="700.0" y="60.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="620.0" y="140.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="620.0" y="220.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="620.0" y="300.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="700.0" y="300.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="780.0" y="300.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="860.0" y="300.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="620.0" y="380.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="620.0" y="460.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="StopGK.GKStopped">
 <graphics><position x="620.0" y="540.0"/></graphics>
 <name><value>StopGK.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.NOT_GKHasBall">
 <graphics><position x="1100.0" y="1980.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKDefend">
 <graphics><position x="1180.0" y="140.0"/></graphics>
 <name><value>GKTask.call.GKDefend</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.GKSeeBall">
 <graphics><position x="1180.0" y="220.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.call.BallInterception">
 <graphics><position x="1180.0" y="300.0"/></graphics>
 <name><value>GKDefend.call.BallInterception</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="1180.0" y="380.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="1180.0" y="460.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="1180.0" y="540.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="1180.0" y="620.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="1180.0" y="700.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="1180.0" y="780.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="1180.0" y="860.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="1180.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="1180.0" y="1020.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="1180.0" y="1100.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="1180.0" y="1180.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="1180.0" y="1260.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="1180.0" y="1340.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="1180.0" y="1420.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="1180.0" y="1500.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="1180.0" y="1580.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="1180.0" y="1660.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="1180.0" y="1740.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="1180.0" y="1820.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="1180.0" y="1900.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="1180.0" y="1980.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="1260.0" y="140.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="1260.0" y="220.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="1260.0" y="300.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="1260.0" y="380.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="1260.0" y="460.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="1260.0" y="540.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="1260.0" y="620.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="1260.0" y="700.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="1260.0" y="780.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="1260.0" y="860.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="1260.0" y="940.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="1260.0" y="1020.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="1260.0" y="1100.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="1260.0" y="1180.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="1260.0" y="1260.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="1260.0" y="1340.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="1260.0" y="1420.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="1260.0" y="1500.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="1260.0" y="1580.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.start.Go2HomePosition">
 <graphics><position x="1260.0" y="1660.0"/></graphics>
 <name><value>GKDefend.start.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.stop.Go2HomePosition">
 <graphics><position x="1260.0" y="1740.0"/></graphics>
 <name><value>GKDefend.stop.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.finish">
 <graphics><position x="1260.0" y="1820.0"/></graphics>
 <name><value>GKDefend.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.GKHasBall">
 <graphics><position x="1260.0" y="1900.0"/></graphics>
 <name><value>GKTask.when.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.DistributeBall2Teammates">
 <graphics><position x="1260.0" y="1980.0"/></graphics>
 <name><value>GKTask.call.DistributeBall2Teammates</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.start.KickBall">
 <graphics><position x="1340.0" y="140.0"/></graphics>
 <name><value>DistributeBall2Teammates.start.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="1340.0" y="220.0"/></graphics>
 <name><value>DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.finish">
 <graphics><position x="1340.0" y="300.0"/></graphics>
 <name><value>DistributeBall2Teammates.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.exit">
 <graphics><position x="1340.0" y="380.0"/></graphics>
 <name><value>GKTask.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.again">
 <graphics><position x="1340.0" y="460.0"/></graphics>
 <name><value>GKTask.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKStop">
 <graphics><position x="1340.0" y="540.0"/></graphics>
 <name><value>GKTask.call.GKStop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.start.StopGK">
 <graphics><position x="1340.0" y="620.0"/></graphics>
 <name><value>GKStop.start.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.stop.StopGK">
 <graphics><position x="1340.0" y="700.0"/></graphics>
 <name><value>GKStop.stop.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.finish">
 <graphics><position x="1340.0" y="780.0"/></graphics>
 <name><value>GKStop.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.finish">
 <graphics><position x="1340.0" y="860.0"/></graphics>
 <name><value>GKTask.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.StopGK to StopGK.GKStopped" source="action.StopGK" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKStopped to StopGK.GKStopped" source="NOT_GKStopped" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="StopGK.GKStopped to action.StopGK" source="StopGK.GKStopped" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="StopGK.GKStopped to GKStopped" source="StopGK.GKStopped" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.begin to GKTask.when.NOT_GKHasBall" source="GKTask.begin" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to GKTask.when.NOT_GKHasBall" source="NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.when.NOT_GKHasBall to GKTask.when.NOT_GKHasBall.held" source="GKTask.when.NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.when.NOT_GKHasBall to NOT_GKHasBall" source="GKTask.when.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.when.NOT_GKHasBall.held to GKTask.call.GKDefend" source="GKTask.when.NOT_GKHasBall.held" target="GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.call.GKDefend to task.GKDefend" source="GKTask.call.GKDefend" target="task.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.call.GKDefend to GKDefend.begin" source="GKTask.call.GKDefend" target="GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.begin to GKDefend.when.GKSeeBall" source="GKDefend.begin" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKSeeBall to GKDefend.when.GKSeeBall" source="GKSeeBall" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.when.GKSeeBall to GKDefend.when.GKSeeBall.held" source="GKDefend.when.GKSeeBall" target="GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.when.GKSeeBall to GKSeeBall" source="GKDefend.when.GKSeeBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.when.GKSeeBall.held to GKDefend.call.BallInterception" source="GKDefend.when.GKSeeBall.held" target="GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.call.BallInterception to task.BallInterception" source="GKDefend.call.BallInterception" target="task.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.call.BallInterception to BallInterception.begin" source="GKDefend.call.BallInterception" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInterception.finish to GKDefend.end" source="BallInterception.finish" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.begin to GKDefend.when.NOT_GKSeeBall" source="GKDefend.begin" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall" source="NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.when.NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall.held" source="GKDefend.when.NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.when.NOT_GKSeeBall to NOT_GKSeeBall" source="GKDefend.when.NOT_GKSeeBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.when.NOT_GKSeeBall.held to GKDefend.start.Go2HomePosition" source="GKDefend.when.NOT_GKSeeBall.held" target="GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.start.Go2HomePosition to action.Go2HomePosition" source="GKDefend.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.start.Go2HomePosition to GKDefend.Go2HomePosition.running" source="GKDefend.start.Go2HomePosition" target="GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Go2HomePosition to GKDefend.stop.Go2HomePosition" source="action.Go2HomePosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.Go2HomePosition.running to GKDefend.stop.Go2HomePosition" source="GKDefend.Go2HomePosition.running" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKInPosition to GKDefend.stop.Go2HomePosition" source="GKInPosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.stop.Go2HomePosition to GKDefend.end" source="GKDefend.stop.Go2HomePosition" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.stop.Go2HomePosition to GKInPosition" source="GKDefend.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.end to GKDefend.finish" source="GKDefend.end" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.GKDefend to GKDefend.finish" source="task.GKDefend" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKDefend.finish to GKTask.loop" source="GKDefend.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.begin to GKTask.when.GKHasBall" source="GKTask.begin" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKHasBall to GKTask.when.GKHasBall" source="GKHasBall" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.when.GKHasBall to GKTask.when.GKHasBall.held" source="GKTask.when.GKHasBall" target="GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.when.GKHasBall to GKHasBall" source="GKTask.when.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.when.GKHasBall.held to GKTask.call.DistributeBall2Teammates" source="GKTask.when.GKHasBall.held" target="GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.call.DistributeBall2Teammates to task.DistributeBall2Teammates" source="GKTask.call.DistributeBall2Teammates" target="task.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.call.DistributeBall2Teammates to DistributeBall2Teammates.begin" source="GKTask.call.DistributeBall2Teammates" target="DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.begin to DistributeBall2Teammates.start.KickBall" source="DistributeBall2Teammates.begin" target="DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.start.KickBall to action.KickBall" source="DistributeBall2Teammates.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.start.KickBall to DistributeBall2Teammates.KickBall.running" source="DistributeBall2Teammates.start.KickBall" target="DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.KickBall to DistributeBall2Teammates.stop.KickBall" source="action.KickBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.KickBall.running to DistributeBall2Teammates.stop.KickBall" source="DistributeBall2Teammates.KickBall.running" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GKHasBall to DistributeBall2Teammates.stop.KickBall" source="NOT_GKHasBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.stop.KickBall to DistributeBall2Teammates.end" source="DistributeBall2Teammates.stop.KickBall" target="DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.stop.KickBall to NOT_GKHasBall" source="DistributeBall2Teammates.stop.KickBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.end to DistributeBall2Teammates.finish" source="DistributeBall2Teammates.end" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.DistributeBall2Teammates to DistributeBall2Teammates.finish" source="task.DistributeBall2Teammates" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="DistributeBall2Teammates.finish to GKTask.loop" source="DistributeBall2Teammates.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.loop to GKTask.loop.exit" source="GKTask.loop" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GameOver to GKTask.loop.exit" source="GameOver" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.loop.exit to GKTask.after.loop" source="GKTask.loop.exit" target="GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.loop.exit to GameOver" source="GKTask.loop.exit" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.loop to GKTask.loop.again" source="GKTask.loop" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_GameOver to GKTask.loop.again" source="NOT_GameOver" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.loop.again to GKTask.begin" source="GKTask.loop.again" target="GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.loop.again to NOT_GameOver" source="GKTask.loop.again" target="NOT_GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.after.loop to GKTask.call.GKStop" source="GKTask.after.loop" target="GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.call.GKStop to task.GKStop" source="GKTask.call.GKStop" target="task.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.call.GKStop to GKStop.begin" source="GKTask.call.GKStop" target="GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.begin to GKStop.start.StopGK" source="GKStop.begin" target="GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.start.StopGK to action.StopGK" source="GKStop.start.StopGK" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.start.StopGK to GKStop.StopGK.running" source="GKStop.start.StopGK" target="GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.StopGK to GKStop.stop.StopGK" source="action.StopGK" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.StopGK.running to GKStop.stop.StopGK" source="GKStop.StopGK.running" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStopped to GKStop.stop.StopGK" source="GKStopped" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.stop.StopGK to GKStop.end" source="GKStop.stop.StopGK" target="GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.stop.StopGK to GKStopped" source="GKStop.stop.StopGK" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.end to GKStop.finish" source="GKStop.end" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.GKStop to GKStop.finish" source="task.GKStop" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKStop.finish to GKTask.end" source="GKStop.finish" target="GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.end to GKTask.finish" source="GKTask.end" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.GKTask to GKTask.finish" source="task.GKTask" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="GKTask.finish to plan.done" source="GKTask.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
</net>
</pnml>
