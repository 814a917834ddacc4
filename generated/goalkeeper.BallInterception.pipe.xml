<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.BallInterception" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="4482.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="4600.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="2648.0" y="390.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="2801.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="3694.0" y="1600.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="3861.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="2992.0" y="390.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="3131.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="4148.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="4301.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="4056.0" y="1600.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="4181.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="2218.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="2322.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="2788.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="2927.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="2454.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="2607.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="3416.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="3541.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="3094.0" y="1600.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="3226.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="1448.0" y="1930.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="1559.0" y="1930.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="4384.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="4516.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="4746.0" y="170.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="4857.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="68.0" y="3038.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="495.0" y="3038.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="179.0" y="3038.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="283.0" y="3038.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="1968.0" y="1600.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="2079.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="11878.0" y="1380.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="11067.0" y="1710.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="10677.0" y="1710.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="12114.0" y="1380.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="13097.0" y="940.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="10532.0" y="720.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="9297.0" y="60.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="10997.0" y="60.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="9297.0" y="2920.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="10857.0" y="2700.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="10937.0" y="2480.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="11257.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="11157.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="9838.0" y="940.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="11417.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="10937.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="11097.0" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="10697.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="11226.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="10157.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="10215.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="10837.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="9957.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="11220.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="10741.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="10497.0" y="940.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="12319.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="11505.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="12077.0" y="940.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="11519.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="10237.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="9517.0" y="940.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="10197.0" y="720.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="9517.0" y="1160.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="12057.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="11177.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="11977.0" y="720.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="10877.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="2708.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="4386.0" y="1710.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="4887.0" y="1710.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="4539.0" y="1710.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="4328.0" y="500.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="2628.0" y="500.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="2988.0" y="500.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="4198.0" y="1710.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="108.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="1981.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="2970.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="3849.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="2472.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="1588.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="3333.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="4727.0" y="1710.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="3668.0" y="1710.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="4728.0" y="280.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="108.0" y="3148.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="2796.0" y="1710.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="2309.0" y="1710.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="5673.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="8071.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="6454.0" y="1820.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="6273.0" y="1820.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="7373.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="6953.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="7729.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="8322.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="8973.0" y="1050.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="5633.0" y="830.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="11037.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="11157.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="11157.0" y="830.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="10537.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="10697.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="11225.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="10802.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="10177.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="10180.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="11073.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="9957.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="9957.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="10857.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="11282.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="10937.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="11817.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="10957.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="10558.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="10511.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="11825.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="12425.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="12117.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="11818.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="11512.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="11497.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="11358.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="10237.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="10197.0" y="830.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="9517.0" y="1050.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="10517.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="9417.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="12157.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="12097.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="11497.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="11177.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="10897.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="10857.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="11497.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="9297.0" y="2810.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4071.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4065.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3625.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3625.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3625.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3625.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="3905.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="3905.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="3705.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="3705.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="2785.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="2785.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="2785.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="2785.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="2725.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="2725.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="2841.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="2841.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="2979.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="2979.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="2723.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="2723.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4163.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4155.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2720.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2723.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2723.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2723.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2979.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2979.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="2841.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="2841.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="2725.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="2725.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="2785.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="2785.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2785.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2785.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="3705.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="3705.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="3905.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="3905.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="3625.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="3625.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="3625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="3625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="3625.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="3625.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="3625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="3625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="4065.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="4071.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2723.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2726.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4316.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4316.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1571.6" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3005.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3005.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4401.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4401.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3876.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3873.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4398.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4401.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3007.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3004.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2885.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2885.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="3925.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="3925.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="3805.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="3805.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="3805.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="3805.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="3765.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="3765.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="3945.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="3945.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="3665.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="3665.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="3665.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="3665.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3665.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3665.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3665.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3665.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="4331.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="4331.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="4404.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="4401.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4401.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4401.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3005.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3005.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1571.6" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4401.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4392.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3711.4" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3709.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4401.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4410.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4341.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4341.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3745.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3745.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3745.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3745.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3745.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3745.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3745.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3745.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4125.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4125.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4125.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4125.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4125.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4125.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4125.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4125.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4125.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4125.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="2925.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="2925.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="3146.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="3146.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3709.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3721.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4893.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4902.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4196.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4205.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4899.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4902.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1576.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="4505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="4505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4902.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4902.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4316.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4328.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4625.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4625.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4625.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4625.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4625.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="4525.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="4525.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="4525.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="4525.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4525.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4525.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4525.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4525.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4525.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4525.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="4525.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="4525.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4525.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4525.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4525.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4525.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="4525.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="4525.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="4683.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="4683.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="4911.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="4902.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4902.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4893.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3721.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3709.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4902.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4899.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4205.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4196.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4902.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4902.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1576.4" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4902.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4905.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4673.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4673.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="4485.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="4485.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="4485.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="4485.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="4485.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="4485.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="4485.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="4485.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4485.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4485.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4485.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4485.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4485.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4485.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4485.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4485.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4485.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4485.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="4585.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="4585.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4585.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4585.0" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="4585.0" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="4585.0" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="4170.2" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="4163.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4163.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4160.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3085.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3085.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3305.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3305.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="3190.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="3190.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="4305.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="4305.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="4305.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="4305.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4305.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4305.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4305.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4305.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4305.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4305.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="3905.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="3905.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="3905.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="3905.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="3905.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="3905.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="3905.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="3905.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="4361.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="4361.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="4561.2" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="4554.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4196.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4199.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4551.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4554.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1574.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4554.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4554.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2816.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2822.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4471.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4471.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="4345.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="4345.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="4345.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="4345.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="4345.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="4345.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="4345.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="4345.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="4345.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="4345.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="3945.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="3945.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="3945.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="3945.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3945.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3945.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="4371.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="4371.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="4566.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="4554.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3709.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3716.2" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4542.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4554.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4554.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4561.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4361.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4361.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3905.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3905.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3905.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3905.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3905.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3905.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3905.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3905.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4305.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4305.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4305.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4305.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4305.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4305.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4305.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4305.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4305.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4305.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3190.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3190.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="3305.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="3305.0" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="3085.0" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="3085.0" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="4160.6" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="4163.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4554.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4551.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4199.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4196.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4554.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4554.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1574.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4554.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4556.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4351.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4351.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3865.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3865.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3865.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3865.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3865.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3865.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3865.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3865.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4245.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4245.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4245.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4245.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4245.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4245.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4245.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4245.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4245.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4245.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3180.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3180.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2670.2" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2663.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4554.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4546.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3879.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3876.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4163.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4165.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4045.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4045.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4045.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4045.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4349.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4196.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4190.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3705.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3705.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3705.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3705.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4085.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4085.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4085.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4085.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="4085.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="4085.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4085.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4085.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="4340.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="4343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1581.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1581.2" y="1874.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="1874.0" curvePoint="false"/>
 <arcpath id="004" x="4605.0" y="1866.0" curvePoint="false"/>
 <arcpath id="005" x="4605.0" y="1812.0" curvePoint="false"/>
 <arcpath id="006" x="5040.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="5040.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="4703.0" y="1646.0" curvePoint="false"/>
 <arcpath id="009" x="4703.0" y="1592.0" curvePoint="false"/>
 <arcpath id="010" x="4605.0" y="1536.0" curvePoint="false"/>
 <arcpath id="011" x="4605.0" y="1482.0" curvePoint="false"/>
 <arcpath id="012" x="4605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="013" x="4605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="014" x="4605.0" y="1316.0" curvePoint="false"/>
 <arcpath id="015" x="4605.0" y="1262.0" curvePoint="false"/>
 <arcpath id="016" x="4605.0" y="1206.0" curvePoint="false"/>
 <arcpath id="017" x="4605.0" y="1152.0" curvePoint="false"/>
 <arcpath id="018" x="4605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="019" x="4605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="020" x="4605.0" y="986.0" curvePoint="false"/>
 <arcpath id="021" x="4605.0" y="932.0" curvePoint="false"/>
 <arcpath id="022" x="4605.0" y="876.0" curvePoint="false"/>
 <arcpath id="023" x="4605.0" y="822.0" curvePoint="false"/>
 <arcpath id="024" x="4605.0" y="766.0" curvePoint="false"/>
 <arcpath id="025" x="4605.0" y="712.0" curvePoint="false"/>
 <arcpath id="026" x="4605.0" y="656.0" curvePoint="false"/>
 <arcpath id="027" x="4605.0" y="602.0" curvePoint="false"/>
 <arcpath id="028" x="4346.0" y="546.0" curvePoint="false"/>
 <arcpath id="029" x="4343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4615.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4615.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3125.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3125.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3315.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3315.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4343.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2663.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2675.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4331.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4349.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4045.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4045.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="4045.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="4045.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4165.4" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4163.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4340.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4085.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4085.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4085.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4085.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4085.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4085.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4085.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4085.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3705.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3705.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3705.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3705.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4190.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4196.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4346.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4605.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4605.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4605.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4605.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4605.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4605.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4605.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4605.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4605.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4605.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4605.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4605.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4605.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4703.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4703.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="5040.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="5040.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="4605.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="4605.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="4605.0" y="1874.0" curvePoint="false"/>
 <arcpath id="027" x="1581.2" y="1874.0" curvePoint="false"/>
 <arcpath id="028" x="1581.2" y="1922.0" curvePoint="false"/>
 <arcpath id="029" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4355.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4085.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4085.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="4085.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="4085.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4497.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4497.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4337.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2816.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2816.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4316.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4310.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2645.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2645.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="2605.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="2605.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="2637.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="2643.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1562.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2425.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2425.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="2783.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="2783.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="3393.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3393.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="3225.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="3225.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="3225.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="3225.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="3225.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="3225.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="3225.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="3225.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="1785.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="1785.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="1445.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="1445.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="2145.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="2145.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="2145.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="2145.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="2145.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="2145.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="2637.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="2643.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3876.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3867.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3785.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3785.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3785.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3785.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3785.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3785.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3785.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3785.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4165.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4165.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4165.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4165.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4165.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4165.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="4165.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="4165.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4165.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4165.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="2649.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="2643.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2663.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2665.4" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2643.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2643.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2637.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2605.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2605.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="2645.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="2645.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4310.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4316.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2637.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2145.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2145.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="2145.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="2145.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="2145.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="2145.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="1445.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="1445.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="1785.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="1785.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3225.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3225.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3225.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3225.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3225.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3225.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3225.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3225.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3393.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3393.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="2783.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="2783.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="2425.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="2425.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="1562.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2643.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2665.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2665.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="2725.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="2725.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="2725.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="2725.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="2725.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="2725.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="2245.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="2245.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3585.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3585.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3585.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3585.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3585.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3585.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3585.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3585.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3709.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3709.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2649.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2810.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2816.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4316.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4322.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3005.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3005.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3295.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3295.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="3009.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="3003.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1578.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1578.8" y="1870.0" curvePoint="false"/>
 <arcpath id="003" x="4565.0" y="1870.0" curvePoint="false"/>
 <arcpath id="004" x="4565.0" y="1866.0" curvePoint="false"/>
 <arcpath id="005" x="4565.0" y="1812.0" curvePoint="false"/>
 <arcpath id="006" x="5030.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="5030.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="4693.0" y="1646.0" curvePoint="false"/>
 <arcpath id="009" x="4693.0" y="1592.0" curvePoint="false"/>
 <arcpath id="010" x="4565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="011" x="4565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="012" x="4565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="013" x="4565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="014" x="4565.0" y="1316.0" curvePoint="false"/>
 <arcpath id="015" x="4565.0" y="1262.0" curvePoint="false"/>
 <arcpath id="016" x="4565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="017" x="4565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="018" x="4565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="019" x="4565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="020" x="4565.0" y="986.0" curvePoint="false"/>
 <arcpath id="021" x="4565.0" y="932.0" curvePoint="false"/>
 <arcpath id="022" x="4565.0" y="876.0" curvePoint="false"/>
 <arcpath id="023" x="4565.0" y="822.0" curvePoint="false"/>
 <arcpath id="024" x="4565.0" y="766.0" curvePoint="false"/>
 <arcpath id="025" x="4565.0" y="712.0" curvePoint="false"/>
 <arcpath id="026" x="4565.0" y="656.0" curvePoint="false"/>
 <arcpath id="027" x="4565.0" y="602.0" curvePoint="false"/>
 <arcpath id="028" x="3009.0" y="546.0" curvePoint="false"/>
 <arcpath id="029" x="3003.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3146.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3152.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3003.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3003.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3709.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3703.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3465.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3465.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3465.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3465.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3465.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="1865.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="1865.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="2565.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="2565.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="2565.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="2565.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="2565.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="2565.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="2565.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="2565.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="2997.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="3003.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3003.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3009.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="3295.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="3295.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="3005.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="3005.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4322.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4316.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3003.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3009.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4565.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4565.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4565.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4565.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4565.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4565.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4565.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4565.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4565.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4565.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4693.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4693.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="5030.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="5030.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="4565.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="4565.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="4565.0" y="1870.0" curvePoint="false"/>
 <arcpath id="027" x="1578.8" y="1870.0" curvePoint="false"/>
 <arcpath id="028" x="1578.8" y="1922.0" curvePoint="false"/>
 <arcpath id="029" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3003.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2997.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="3010.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="3007.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3003.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3003.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4205.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4205.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4205.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4205.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4205.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4205.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4205.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4205.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4205.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4205.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3825.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3825.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3825.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3825.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3825.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3825.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3825.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3825.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3873.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3876.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1569.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2965.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2965.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4213.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4213.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4071.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4071.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4210.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4213.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4213.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4213.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2965.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2965.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1569.2" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4213.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4216.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4193.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4196.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1451.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="185.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="185.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="185.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="105.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="105.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="105.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="105.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="105.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="105.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="028" x="105.0" y="436.0" curvePoint="false"/>
 <arcpath id="029" x="105.0" y="382.0" curvePoint="false"/>
 <arcpath id="030" x="123.0" y="326.0" curvePoint="false"/>
 <arcpath id="031" x="123.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4163.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4151.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="120.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="105.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="105.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="105.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="105.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="185.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="185.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="185.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="1451.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="1463.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="126.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4304.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4316.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3103.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2003.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1996.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3709.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3697.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2008.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1996.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2622.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2619.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1998.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1996.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2233.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2230.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1984.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1996.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1996.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2003.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3103.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1996.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2008.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3697.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3709.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1996.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1993.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2466.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2469.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1996.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1988.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2331.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2337.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3110.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2992.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2985.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3709.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3701.8" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2997.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2985.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2622.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2977.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2985.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2803.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2806.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2982.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2985.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2985.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2992.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3110.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2985.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2997.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3701.8" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3709.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2985.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2973.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2472.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2469.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2985.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2987.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2945.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2942.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3121.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3861.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3709.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3706.6" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3876.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2622.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2631.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3856.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3431.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3434.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3866.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3861.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3121.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3876.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3706.6" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3709.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3852.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2478.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2469.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3871.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3559.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3556.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3107.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2494.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2487.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2663.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2655.8" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1865.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1865.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="2105.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="2105.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2105.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2105.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="2105.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="2105.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1405.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1405.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="1745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="1745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="3145.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="3145.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="3145.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="3145.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3145.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3145.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3383.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3383.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="2499.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="2487.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2942.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2939.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2489.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2487.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2233.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2236.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2475.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2487.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2487.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2494.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3107.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2487.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2499.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3383.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3383.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3145.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3145.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3145.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3145.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3145.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3145.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="1745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="1745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="1405.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="1405.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="2105.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="2105.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="2105.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="2105.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="2105.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="2105.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="1865.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="1865.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2655.8" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2663.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2487.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2484.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2800.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2803.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2487.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2479.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2337.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2337.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3097.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1615.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1603.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2663.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2651.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="145.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="145.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="145.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="145.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="145.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="145.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="145.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="145.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="565.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="565.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="925.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="925.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="925.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="925.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="925.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="925.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="925.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="925.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="1485.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="1485.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="1591.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="1603.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2942.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2933.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1610.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1603.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2469.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2460.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1595.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1603.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1615.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3097.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1591.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1485.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1485.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="925.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="925.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="925.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="925.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="925.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="925.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="925.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="925.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="565.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="565.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="145.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="145.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="145.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="145.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="145.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="145.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="145.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="145.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2651.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2663.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1605.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2794.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2803.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1600.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2613.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2622.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3114.1428571428573" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3345.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2663.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2660.6" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2045.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2045.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="2185.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="2185.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2185.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2185.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="2185.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="2185.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1485.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1485.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="1825.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="1825.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="3305.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="3305.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="3305.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="3305.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3305.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3305.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3305.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3305.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3403.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3403.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="3350.4" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="3348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2942.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2951.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3340.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3431.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3428.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3355.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3345.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3114.1428571428573" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3350.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3403.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3403.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3305.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3305.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3305.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3305.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3305.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3305.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3305.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3305.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="1825.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="1825.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="1485.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="1485.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="2185.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="2185.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="2185.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="2185.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="2185.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="2185.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="2045.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="2045.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2660.6" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2663.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3336.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2812.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2803.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3360.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3553.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3556.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2337.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2343.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4736.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4742.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4399.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4742.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4742.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4742.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4736.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2343.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2337.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4742.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4748.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4531.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4531.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1566.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2805.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2805.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3683.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3683.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4196.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4187.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3689.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3683.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3117.5714285714284" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3677.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3683.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3683.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3683.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2805.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2805.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1566.8" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3683.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3689.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4187.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4196.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3683.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3683.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3250.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3241.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4163.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4175.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4737.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4743.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4761.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4761.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4743.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4743.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4743.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4737.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4175.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4163.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4743.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4749.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4872.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4872.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="3053.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="3084.0" curvePoint="false"/>
 <arcpath id="002" x="117.0" y="3140.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="3163.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="298.0" y="3053.0" curvePoint="false"/>
 <arcpath id="001" x="298.0" y="3084.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="3140.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="3163.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="3163.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="3140.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="3084.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="3053.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="3163.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="3140.0" curvePoint="false"/>
 <arcpath id="002" x="194.0" y="3084.0" curvePoint="false"/>
 <arcpath id="003" x="194.0" y="3053.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1564.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2465.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2465.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="2811.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="2811.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1992.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2808.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2811.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2811.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2811.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2465.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2465.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1564.4" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2811.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2814.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2097.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2094.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2094.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2091.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2327.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2324.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2324.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2321.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1986.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11893.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11887.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5688.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5688.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1975.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1975.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="5682.0" y="1544.0" curvePoint="false"/>
 <arcpath id="004" x="5682.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="5688.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3241.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3241.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5694.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5688.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5688.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5688.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="11887.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="11893.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5688.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5682.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5682.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="1975.0" y="1544.0" curvePoint="false"/>
 <arcpath id="004" x="1975.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5688.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5688.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3097.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11893.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11893.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8086.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8086.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1991.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8080.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8086.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4196.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4196.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8092.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8086.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8086.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8086.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="11893.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="11893.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8086.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8080.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1991.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8086.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8086.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4071.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4071.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11082.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11079.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6472.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="6469.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1980.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1968.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1968.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="6466.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="6469.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1463.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="6466.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="6469.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6469.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6472.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="11079.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="11082.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6469.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6466.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1968.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1968.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="1980.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6469.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6472.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1586.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10692.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10680.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6294.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="6288.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1974.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1948.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1948.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1948.0" y="1760.0" curvePoint="false"/>
 <arcpath id="005" x="6282.0" y="1760.0" curvePoint="false"/>
 <arcpath id="006" x="6282.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="6288.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3100.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1958.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1958.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1958.0" y="1764.0" curvePoint="false"/>
 <arcpath id="005" x="6288.0" y="1764.0" curvePoint="false"/>
 <arcpath id="006" x="6288.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="6288.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1583.6" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="6291.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="6288.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6288.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6294.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="10680.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="10692.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6288.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6282.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="6282.0" y="1760.0" curvePoint="false"/>
 <arcpath id="003" x="1948.0" y="1760.0" curvePoint="false"/>
 <arcpath id="004" x="1948.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="1948.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="1974.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6288.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6288.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="6288.0" y="1764.0" curvePoint="false"/>
 <arcpath id="003" x="1958.0" y="1764.0" curvePoint="false"/>
 <arcpath id="004" x="1958.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="1958.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="3100.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6288.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6285.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1457.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1463.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12129.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12121.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7388.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7388.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1983.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7376.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7388.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4391.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7400.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7388.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2337.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2337.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7385.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7388.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2803.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2803.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7390.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7388.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7388.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7388.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12121.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12129.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7388.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7376.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1983.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7388.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7400.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4391.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4399.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7388.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7380.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2233.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2233.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7388.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7395.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2942.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2942.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12129.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12117.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6968.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6968.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1979.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6956.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6968.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4387.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6980.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6968.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2337.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2331.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6965.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6968.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2469.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2469.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6970.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6968.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6968.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6968.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12117.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12129.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6968.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6956.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1979.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6968.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6980.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4387.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4399.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6968.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6960.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2227.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2233.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6968.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6975.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2622.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2622.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12129.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12125.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7744.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1987.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7732.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4395.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7756.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2337.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2343.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7741.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3431.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3431.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7746.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7744.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7744.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12125.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12129.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7744.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7732.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1987.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7744.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7756.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4395.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4399.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7744.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7736.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2239.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2233.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7744.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7751.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3556.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3556.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12129.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12129.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8337.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8337.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1995.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8328.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8337.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4399.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8346.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8337.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4196.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4202.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8340.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8337.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8337.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8337.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12129.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12129.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8337.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8328.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1995.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8337.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8346.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4399.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4399.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8337.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8334.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4077.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4071.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13112.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="13106.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="8988.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="8988.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4531.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4531.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8563.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8563.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="8510.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="8510.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="8510.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="8510.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="8510.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="8510.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="8985.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="8988.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8988.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="8988.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="13106.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="13112.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8988.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="8991.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="8970.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="8970.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="8970.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="8970.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="8970.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="8970.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="8970.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="8970.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="4403.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="4399.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10547.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10544.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="5648.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="5648.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1983.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1971.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1971.0" y="1540.0" curvePoint="false"/>
 <arcpath id="003" x="5630.0" y="1540.0" curvePoint="false"/>
 <arcpath id="004" x="5630.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="5630.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="5630.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="5630.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="5630.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="5630.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="5630.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="5630.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="5170.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="5170.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="5170.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="5170.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="5648.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="5648.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3241.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3235.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5550.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5550.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="5550.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="5550.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="5550.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="5550.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="5550.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="5550.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="5130.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="5130.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="5130.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="5130.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="5642.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="5648.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5648.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="5648.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="10544.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="10547.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5648.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="5648.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="5170.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="5170.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="5170.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="5170.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="5630.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="5630.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="5630.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="5630.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="5630.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="5630.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="5630.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="5630.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="5630.0" y="1540.0" curvePoint="false"/>
 <arcpath id="015" x="1971.0" y="1540.0" curvePoint="false"/>
 <arcpath id="016" x="1971.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="1983.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5648.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="5654.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="5850.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="5850.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="6190.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="6190.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="7270.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="7270.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="7270.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="7270.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="7270.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="7270.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="7320.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="7320.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="3103.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11012.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="11003.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="10974.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="10974.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="11052.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="11052.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3709.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3715.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="12794.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="12794.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="12794.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="12794.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="12794.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="12794.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="12794.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="12794.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="11194.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="11194.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="11894.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="11894.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="11894.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="11894.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="11894.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="11894.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="11894.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="11894.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="11714.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="11714.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="11714.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="11714.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="11055.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="11052.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11052.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11049.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11094.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11094.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="11272.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="11272.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11052.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11055.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11714.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11714.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="11714.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="11714.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="11894.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="11894.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="11894.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="11894.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="11894.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="11894.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="11894.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="11894.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="11194.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="11194.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="12794.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="12794.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="12794.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="12794.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="12794.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="12794.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="12794.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="12794.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="3715.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="3709.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11272.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11272.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11172.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11172.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11172.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11172.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11172.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11172.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11172.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11172.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11172.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11172.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11172.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11169.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="9853.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="9853.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11172.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11175.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11432.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11432.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11432.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11426.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10552.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10552.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3241.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3247.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="10393.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="10393.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="10470.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="10470.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="10390.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="10390.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="10426.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="10426.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="10549.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="10552.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10552.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10555.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10712.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10712.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10552.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10549.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10426.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10426.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="10390.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="10390.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10470.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10470.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10393.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10393.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="3247.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="3241.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10712.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10712.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10712.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10712.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10712.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10715.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11893.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11893.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10712.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10709.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11241.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11241.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11893.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11899.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11243.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11240.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11241.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11241.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11237.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11240.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3109.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11237.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11240.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11240.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11243.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11354.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11354.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11454.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11454.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11509.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11509.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11154.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11154.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="11121.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="11112.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11240.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11237.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3109.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11432.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11432.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10817.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10817.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3115.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3115.0" y="1548.0" curvePoint="false"/>
 <arcpath id="003" x="12136.0" y="1548.0" curvePoint="false"/>
 <arcpath id="004" x="12136.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="12136.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="12091.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="12091.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="11844.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="11844.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="11816.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="11816.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="10820.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="10817.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10817.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10814.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10172.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10172.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10817.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10820.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11816.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11816.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="11844.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="11844.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="12091.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="12091.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="12136.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="12136.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="12136.0" y="1548.0" curvePoint="false"/>
 <arcpath id="011" x="3115.0" y="1548.0" curvePoint="false"/>
 <arcpath id="012" x="3115.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10172.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10175.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10192.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10192.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10192.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10192.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="10230.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="10230.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10230.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="10230.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10195.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10195.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10195.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10198.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10894.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10894.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11082.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11082.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10195.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10192.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10734.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10734.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10852.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10852.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11082.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11085.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11094.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11088.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10852.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10852.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11088.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11088.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3241.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3238.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11082.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="11088.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11088.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11088.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11034.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11034.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11103.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11112.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11088.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11082.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="3238.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="3241.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10172.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10169.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="9972.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="9972.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9972.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="9972.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="9972.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="9972.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9972.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="9972.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="9972.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="9972.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9972.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9969.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10654.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10654.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10689.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10692.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9972.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9975.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10934.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10934.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11235.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11235.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10692.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10698.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10869.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10872.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11235.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11232.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10875.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10872.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1475.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="10869.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="10872.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10872.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10875.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11074.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11074.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11109.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11112.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10872.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10869.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1475.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1463.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10692.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10704.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11297.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11297.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11235.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11238.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11303.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11297.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3241.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3244.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2459.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2459.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11291.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="11297.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11297.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11297.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11114.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11114.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11115.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11112.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11297.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11291.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2459.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2459.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="3244.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="3241.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11112.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="11109.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="10955.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="10952.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1466.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="10949.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="10952.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10952.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="10952.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="10952.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="10952.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10952.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="10949.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1466.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1463.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11112.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="11115.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="11832.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="11832.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1577.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2685.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2685.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="11826.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="11832.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11832.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11838.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="13384.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="13384.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="13384.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="13384.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="13384.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="13384.0" y="1812.0" curvePoint="false"/>
 <arcpath id="008" x="13384.0" y="1756.0" curvePoint="false"/>
 <arcpath id="009" x="13384.0" y="1702.0" curvePoint="false"/>
 <arcpath id="010" x="13384.0" y="1646.0" curvePoint="false"/>
 <arcpath id="011" x="13384.0" y="1592.0" curvePoint="false"/>
 <arcpath id="012" x="13384.0" y="1536.0" curvePoint="false"/>
 <arcpath id="013" x="13384.0" y="1482.0" curvePoint="false"/>
 <arcpath id="014" x="13384.0" y="1426.0" curvePoint="false"/>
 <arcpath id="015" x="13384.0" y="1372.0" curvePoint="false"/>
 <arcpath id="016" x="13384.0" y="1316.0" curvePoint="false"/>
 <arcpath id="017" x="13384.0" y="1262.0" curvePoint="false"/>
 <arcpath id="018" x="13384.0" y="1206.0" curvePoint="false"/>
 <arcpath id="019" x="13384.0" y="1152.0" curvePoint="false"/>
 <arcpath id="020" x="13384.0" y="1096.0" curvePoint="false"/>
 <arcpath id="021" x="13384.0" y="1042.0" curvePoint="false"/>
 <arcpath id="022" x="11438.0" y="986.0" curvePoint="false"/>
 <arcpath id="023" x="11432.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11832.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11826.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="2685.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="2685.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1577.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10952.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="10952.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="10969.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="10972.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9853.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9853.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="9786.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="9786.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="9800.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="9800.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="9574.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="9574.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="9574.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="9574.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="9574.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="9574.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="10454.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="10454.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="10454.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="10454.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="10454.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="10454.0" y="1866.0" curvePoint="false"/>
 <arcpath id="018" x="10854.0" y="1922.0" curvePoint="false"/>
 <arcpath id="019" x="10854.0" y="1976.0" curvePoint="false"/>
 <arcpath id="020" x="10854.0" y="2032.0" curvePoint="false"/>
 <arcpath id="021" x="10854.0" y="2086.0" curvePoint="false"/>
 <arcpath id="022" x="11115.0" y="2142.0" curvePoint="false"/>
 <arcpath id="023" x="11115.0" y="2196.0" curvePoint="false"/>
 <arcpath id="024" x="11073.0" y="2252.0" curvePoint="false"/>
 <arcpath id="025" x="11073.0" y="2306.0" curvePoint="false"/>
 <arcpath id="026" x="10975.0" y="2362.0" curvePoint="false"/>
 <arcpath id="027" x="10972.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10972.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="10972.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="10949.6" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="10952.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11272.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11266.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="10573.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="10573.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10573.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="10573.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10756.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10756.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10756.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10756.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="10526.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="10526.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10526.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10529.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10839.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10839.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="11056.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="11056.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="11874.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="11874.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="11874.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="11874.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="12135.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="12129.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10526.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10523.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10512.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10512.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12129.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12141.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11843.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11840.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10512.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10512.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11036.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11036.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="10994.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="10994.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="10973.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="10973.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="11865.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="11865.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="11837.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="11840.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3876.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3885.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11837.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11840.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11840.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11843.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10554.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10554.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10554.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10554.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="10779.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="10779.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="10894.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="10894.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="10894.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="10894.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="11125.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="11125.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="11083.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="11083.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="11114.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="11114.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="10954.4" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="10952.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11840.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11837.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3885.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3876.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11272.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11278.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="12440.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="12440.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12440.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="12440.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="12334.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="12334.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12334.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="12334.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="12132.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="12132.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12132.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="12135.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="13109.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="13112.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12132.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="12129.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="12092.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="12092.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13112.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="13118.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11836.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11833.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12092.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="12092.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11830.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11833.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4411.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="4411.0" y="1560.0" curvePoint="false"/>
 <arcpath id="003" x="13374.0" y="1560.0" curvePoint="false"/>
 <arcpath id="004" x="13374.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="13374.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="13374.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="13374.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="13374.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="13374.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="13374.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="13374.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="11836.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="11833.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11833.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11830.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11520.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11520.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11833.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11836.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="13374.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="13374.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="13374.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="13374.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="13374.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="13374.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="13374.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="13374.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="13374.0" y="1560.0" curvePoint="false"/>
 <arcpath id="011" x="4411.0" y="1560.0" curvePoint="false"/>
 <arcpath id="012" x="4411.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="4399.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11520.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11520.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11527.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11527.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11527.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11530.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12129.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12129.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11527.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11524.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11534.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11534.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12129.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12137.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11515.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11512.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11534.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11534.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11509.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11512.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3876.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3879.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11509.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11512.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11512.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11515.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10414.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10414.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10414.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10414.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="10414.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="10414.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="10794.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="10794.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="10754.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="10754.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="10754.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="10754.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="10754.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="10754.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="10754.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="10754.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="10944.8" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="10952.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11512.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11509.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3879.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3876.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11012.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="11009.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="11234.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="11234.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="11373.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="11373.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2663.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2663.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="11370.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="11373.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11373.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11376.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="10234.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="10234.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="10252.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="10252.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11373.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11370.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2663.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2663.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10252.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="10252.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="10252.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="10252.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10252.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="10255.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10547.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10547.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10252.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="10249.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10212.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10212.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10547.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10550.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="10215.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="10212.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10212.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10212.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="10209.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="10212.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3121.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3121.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="12146.0" y="1552.0" curvePoint="false"/>
 <arcpath id="004" x="12146.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="12146.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="12101.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="12101.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="11854.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="11854.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="11826.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="11826.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="11046.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="11046.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="10829.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="10829.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="10215.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="10212.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10212.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10209.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="9532.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="9532.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10212.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10215.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10829.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10829.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="11046.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="11046.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="11826.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="11826.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="11854.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="11854.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="12101.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="12101.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="12146.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="12146.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="12146.0" y="1552.0" curvePoint="false"/>
 <arcpath id="015" x="3121.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="3121.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="3109.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9532.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9532.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="9532.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="9532.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9532.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="9535.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="9810.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="9810.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="9774.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="9774.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="9774.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="9774.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="9774.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="9774.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="10694.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="10694.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="10695.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="10692.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9532.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="9529.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="9532.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="9532.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10692.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10692.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10535.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10532.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9532.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="9535.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="9634.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="9634.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="9634.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="9634.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="9634.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="9634.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="10514.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="10514.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="10514.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="10514.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="10529.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="10532.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1469.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="10529.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="10532.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10532.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10535.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="10934.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="10934.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="10934.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="10934.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="11135.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="11135.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="11093.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="11093.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="11124.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="11124.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="10959.2" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="10952.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10532.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10529.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1469.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1463.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10692.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10686.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="9438.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="9432.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9532.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="9529.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="9434.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="9434.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="9434.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="9434.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="9434.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="9434.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="9434.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="9434.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="9434.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="9434.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="9432.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="9432.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3241.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3232.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="9426.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="9432.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9432.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="9432.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="9414.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="9414.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="10714.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="10714.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="10714.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="10714.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="10714.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="10714.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="10714.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="10714.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="10940.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="10952.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9432.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="9426.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="3232.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="3241.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11012.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="11015.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="12334.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="12334.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="12172.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="12172.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3007.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3007.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="12169.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="12172.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12172.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="12175.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="12114.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="12114.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="12072.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="12072.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12172.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="12169.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3007.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="3007.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12072.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="12072.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="12112.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="12112.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12112.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="12115.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="13134.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="13134.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="13134.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="13134.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="13115.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="13112.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12112.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="12109.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11992.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11992.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13112.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="13112.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11515.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11512.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11992.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11992.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11974.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11974.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="11974.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="11974.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="11509.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="11512.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4399.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4407.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="4407.0" y="1556.0" curvePoint="false"/>
 <arcpath id="003" x="13314.0" y="1556.0" curvePoint="false"/>
 <arcpath id="004" x="13314.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="13314.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="13314.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="13314.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="13314.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="13314.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="13314.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="13314.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="11515.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="11512.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11512.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11509.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11192.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11192.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11512.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11515.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="13314.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="13314.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="13314.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="13314.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="13314.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="13314.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="13314.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="13314.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="13314.0" y="1556.0" curvePoint="false"/>
 <arcpath id="011" x="4407.0" y="1556.0" curvePoint="false"/>
 <arcpath id="012" x="4407.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="4399.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11192.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11192.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11192.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11192.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11192.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11195.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12123.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12129.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11192.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11189.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="10892.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="10892.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12129.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12133.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10918.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10912.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10892.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="10892.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10912.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10912.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3146.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3140.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1105.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1105.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1105.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1105.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1105.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1105.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="1065.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="1065.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1165.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1165.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="1485.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="1485.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="1285.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="1285.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="1285.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="1285.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="1625.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="1625.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="10906.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="10912.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10912.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10912.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11494.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11494.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11534.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11534.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11534.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11534.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11254.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11254.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="11254.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="11254.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="11145.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="11145.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="11114.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="11114.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="11134.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="11134.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="10964.0" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="10952.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10912.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10906.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="1625.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="1625.0" y="1372.0" curvePoint="false"/>
 <arcpath id="004" x="1285.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="1285.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="1285.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="1285.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="1485.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="1485.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="1165.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="1165.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="1065.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="1065.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="1105.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="1105.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="1105.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="1105.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="1105.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="1105.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="3140.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="3146.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10952.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10949.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="10875.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="10872.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1463.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1460.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1385.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1385.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1385.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1385.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="1385.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="1385.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="1385.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="1385.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="1385.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="1385.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="10869.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="10872.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10872.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="10872.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="10872.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="10872.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10872.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="10869.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1385.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1385.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1385.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1385.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="1385.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="1385.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="1385.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="1385.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="1385.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="1385.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1460.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1463.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10952.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10955.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="11512.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="11512.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1574.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1571.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2505.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2505.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2365.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2365.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="2365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="2365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="2365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="2365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="2365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="2365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="11506.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="11512.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11512.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11518.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="13394.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="13394.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="13394.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="13394.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="13394.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="13394.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="13394.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="13394.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="13394.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="13394.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="13394.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="13394.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="13394.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="13394.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="13394.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="13394.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="13394.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="13394.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="13394.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="13394.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="13394.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="13394.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="13394.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="13394.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="13394.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="13394.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="13394.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="13394.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="13394.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="13394.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="13394.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="13394.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="13394.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="13394.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="13394.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="13394.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="13394.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="13394.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="13394.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="13394.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="13394.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="13394.0" y="272.0" curvePoint="false"/>
 <arcpath id="044" x="13394.0" y="216.0" curvePoint="false"/>
 <arcpath id="045" x="13394.0" y="162.0" curvePoint="false"/>
 <arcpath id="046" x="11021.0" y="106.0" curvePoint="false"/>
 <arcpath id="047" x="11012.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11512.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11506.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="2365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="2365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="2365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="2365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="2365.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="2365.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="2505.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="2505.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1571.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1574.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10872.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="10872.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="9315.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="9312.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9312.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="9312.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="9294.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="9294.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="9294.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="9294.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="9294.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="9294.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="9294.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="9294.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="9294.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="9294.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="9294.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="9294.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="9294.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="9294.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="9294.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="9294.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="9294.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="9294.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="9294.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="9294.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="9294.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="9294.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="9294.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="9294.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="9294.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="9294.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="9294.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="9294.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="9294.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="9294.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="9294.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="9294.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="9294.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="9294.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="9294.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="9294.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="9294.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="9294.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="9294.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="9294.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="9294.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="9294.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="9294.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="9294.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="9294.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="9294.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="9294.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="9294.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="9309.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="9312.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to plan.done" source="BallInterception.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9312.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9312.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="9312.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="9312.0" y="2935.0" curvePoint="false"/>
</arc>
</net>
</pnml>
