<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.BallInterception" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="3792.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="3910.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="1883.0" y="390.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="2036.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="2899.0" y="1600.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="3066.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="2293.0" y="390.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="2432.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="3458.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="3611.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="3261.0" y="1600.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="3386.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="1423.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="1527.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="1993.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="2132.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="1659.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="1812.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="2621.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="2746.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="2299.0" y="1600.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="2431.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="773.0" y="1930.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="884.0" y="1930.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="3589.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="3721.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="4083.0" y="170.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="4194.0" y="170.0"/></graphics>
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
 <graphics><position x="1173.0" y="1600.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="1284.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="11158.0" y="1380.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="10848.0" y="1710.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="10458.0" y="1710.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="8895.0" y="1380.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="9591.0" y="940.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="7581.0" y="720.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="6841.0" y="60.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="8106.0" y="60.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="6841.0" y="2920.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="7891.0" y="2700.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="8031.0" y="2480.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="8441.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="8296.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="9928.0" y="940.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="11123.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="10703.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="10893.0" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="10493.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="10778.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="10118.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="10296.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="10618.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="10038.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="11001.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="7790.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="7471.0" y="940.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="9383.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="8659.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="9126.0" y="940.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="8526.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="7286.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="6986.0" y="940.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="7246.0" y="720.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="6986.0" y="1160.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="9091.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="8331.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="9041.0" y="720.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="7926.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="1988.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="3696.0" y="1710.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="4197.0" y="1710.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="3849.0" y="1710.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="3683.0" y="500.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="1848.0" y="500.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="2328.0" y="500.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="3508.0" y="1710.0"/></graphics>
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
 <graphics><position x="1291.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="2280.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="3159.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="1782.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="898.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="2643.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="4037.0" y="1710.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="2978.0" y="1710.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="4083.0" y="280.0"/></graphics>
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
 <graphics><position x="2106.0" y="1710.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="1619.0" y="1710.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="4698.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="6246.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="5119.0" y="1820.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="4938.0" y="1820.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="5548.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="5168.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="5904.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="6497.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="5883.0" y="1050.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="4658.0" y="830.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="8146.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="8296.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="8296.0" y="830.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="10333.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="10493.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="10928.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="10598.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="10254.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="10261.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="10839.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="10038.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="10038.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="10623.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="11048.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="10703.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="11343.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="10738.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="7607.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="7560.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="8929.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="9489.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="9196.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="8972.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="8666.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="8601.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="8481.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="7286.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="7246.0" y="830.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="6986.0" y="1050.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="7506.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="6901.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="9236.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="9161.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="8651.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="8331.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="7961.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="7891.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="8651.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="6841.0" y="2810.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3276.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3270.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2845.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="2845.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="2845.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="2845.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="2845.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="2845.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="2845.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="2845.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="3185.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="3185.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="2925.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="2925.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="2095.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="2095.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="2095.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="2095.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="2020.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="2020.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="2061.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="2061.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="2214.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="2214.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="2003.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="2003.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3473.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3465.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2000.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2003.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2003.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2003.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2214.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2214.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="2061.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="2061.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="2020.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="2020.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="2095.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="2095.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2095.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2095.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="2925.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="2925.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="3185.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="3185.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="2845.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="2845.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="2845.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="2845.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="2845.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="2845.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="2845.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="2845.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="3270.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="3276.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2003.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2006.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3626.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3626.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="896.6" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2360.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2360.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3711.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3711.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3081.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3078.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3708.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3711.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2308.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2305.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2210.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2210.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="3220.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="3220.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="3070.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="3070.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="3070.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="3070.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="3000.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="3000.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="3255.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="3255.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="2885.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="2885.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="2885.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="2885.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="2885.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="2885.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="2885.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="2885.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3536.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3536.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="3714.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="3711.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3711.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3711.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2360.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2360.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="896.6" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3711.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3702.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2916.4" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2914.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3711.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3720.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3546.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3546.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="2965.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="2965.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="2965.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="2965.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="2965.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="2965.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="2965.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="2965.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="3420.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="3420.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="3420.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="3420.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="3420.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="3420.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="3420.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="3420.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3420.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3420.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="2250.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="2250.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2447.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2447.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2914.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2926.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4203.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4212.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3401.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3410.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4209.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4212.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="901.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3845.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3845.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4212.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4212.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3626.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3638.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4025.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4025.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4025.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4025.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4025.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4025.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="3880.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="3880.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="3880.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="3880.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="3880.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="3880.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="3880.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="3880.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="3880.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="3880.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="3880.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="3880.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="3880.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="3880.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="3880.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="3880.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="3880.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="3880.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="3888.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="3888.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="4221.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="4212.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4212.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4203.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2926.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2914.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4212.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4209.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3410.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3401.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4212.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4212.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3845.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3845.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="901.4" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4212.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4215.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3878.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3878.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3810.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3810.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3810.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3810.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3810.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3810.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3810.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3810.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="3810.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="3810.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="3810.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="3810.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="3810.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="3810.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="3810.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="3810.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3810.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3810.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3955.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3955.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="3955.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="3955.0" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="3955.0" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="3955.0" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="3480.2" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="3473.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3473.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3470.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2470.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2470.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="2606.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="2606.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="2530.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="2530.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="3645.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="3645.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="3645.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="3645.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="3645.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="3645.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="3645.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="3645.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="3645.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="3645.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="3185.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="3185.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="3185.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="3185.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="3185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="3185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="3185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="3185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="3566.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="3566.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="3871.2" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3401.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3404.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3861.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="899.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3864.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2051.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2057.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3826.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3826.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="3715.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="3715.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="3715.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="3715.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="3715.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="3715.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="3715.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="3715.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="3715.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="3715.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="3255.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="3255.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="3255.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="3255.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3255.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3255.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3255.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3255.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3576.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3576.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="3876.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2914.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2921.2" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3852.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3864.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3871.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3566.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3566.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3185.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3185.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3185.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3185.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="3645.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="3645.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="3645.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="3645.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="3645.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="3645.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="3645.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="3645.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3645.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3645.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="2530.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="2530.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2606.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2606.0" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="2470.0" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="2470.0" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="3470.6" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="3473.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3861.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3404.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3401.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3864.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="899.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3866.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3556.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3556.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3145.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3145.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3145.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3145.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3145.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3145.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="3600.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="3600.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="3600.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="3600.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="3600.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="3600.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="3600.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="3600.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3600.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3600.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="2520.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="2520.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="1905.2" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="1898.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3864.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3856.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3084.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3081.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3473.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3475.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3310.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3310.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3310.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3310.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="3704.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="3698.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3401.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3395.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2925.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="2925.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="2925.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="2925.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="2925.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="2925.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="2925.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="2925.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="3380.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="3380.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="3380.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="3380.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="3380.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="3380.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="3380.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="3380.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="3380.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="3380.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="3695.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="3698.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="906.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3990.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3990.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4350.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4350.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="3990.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3990.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="3990.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="3990.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="3990.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="3990.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="3990.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="3990.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="3990.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="3990.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="3990.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="3990.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="3990.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="3990.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="3990.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="3990.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="3990.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="3990.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="3990.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="3990.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="3701.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="3698.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3925.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3925.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2540.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2540.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="2616.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="2616.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="3698.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="3698.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1910.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3686.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3698.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3698.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3704.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="3310.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="3310.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="3310.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="3310.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="3475.4" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="3473.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3698.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3695.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3380.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3380.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="3380.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="3380.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3380.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3380.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="3380.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="3380.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3380.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3380.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="2925.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="2925.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="2925.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="2925.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="2925.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="2925.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="2925.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="2925.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3395.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3401.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3698.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3701.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3990.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3990.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="3990.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="3990.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3990.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3990.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="3990.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="3990.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3990.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3990.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3990.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3990.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3990.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3990.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3990.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3990.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3990.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3990.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3990.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3990.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="4350.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="4350.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3990.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3990.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="906.2" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3698.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3710.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="3380.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="3380.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="3380.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="3380.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="3807.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="3807.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3698.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3692.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2051.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2051.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3626.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3620.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1880.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1880.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1810.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1810.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1857.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1863.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="887.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1615.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="1615.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="2093.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="2093.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="2598.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="2598.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="2625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="2625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="2625.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="2625.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="2625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="2625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="2625.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="2625.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="1035.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="1035.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="770.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="770.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="1365.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="1365.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="1365.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="1365.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="1365.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="1365.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="1857.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="1863.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3081.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3072.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3035.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3035.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3035.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3035.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3035.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3035.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3035.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3035.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="3490.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="3490.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="3490.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="3490.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="3490.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="3490.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="3490.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="3490.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="3490.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="3490.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="1869.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="1863.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1900.4" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1863.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1857.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="1810.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="1810.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="1880.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="1880.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="3620.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="3626.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1857.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1365.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1365.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="1365.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="1365.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="1365.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="1365.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="770.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="770.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="1035.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="1035.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="2625.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="2625.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="2625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="2625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="2625.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="2625.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="2625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="2625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="2598.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="2598.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="2093.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="2093.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="1615.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="1615.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="887.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1863.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1915.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1915.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="2020.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="2020.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="2020.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="2020.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="2020.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="2020.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="1450.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="1450.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="2805.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="2805.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="2805.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="2805.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="2805.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="2805.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="2805.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="2805.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="2914.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="2914.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1869.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2045.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2051.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3626.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3632.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2360.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2360.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="2596.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="2596.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="2349.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="2343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="903.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3920.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3920.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4340.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4340.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="3920.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3920.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="3920.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="3920.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="3920.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="3920.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="3920.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="3920.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="3920.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="3920.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="3920.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="3920.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="3920.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="3920.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="3920.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="3920.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="3920.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="3920.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="3920.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="3920.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="2349.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="2343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2447.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2453.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2343.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2914.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2908.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2745.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="2745.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="2745.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="2745.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="2745.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="2745.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="2745.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="2745.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="1115.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="1115.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="1770.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="1770.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="1770.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="1770.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="1770.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="1770.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="1770.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="1770.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="2337.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="2343.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2349.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2596.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2596.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="2360.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="2360.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="3632.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="3626.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2349.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3920.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3920.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="3920.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="3920.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3920.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3920.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="3920.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="3920.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3920.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3920.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3920.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3920.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3920.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3920.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3920.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3920.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3920.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3920.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3920.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3920.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="4340.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="4340.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3920.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3920.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="903.8" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2337.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2311.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2308.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2343.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2343.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3530.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3530.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="3530.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="3530.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3530.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3530.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="3530.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="3530.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3530.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3530.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3105.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3105.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3078.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3081.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="894.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2290.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2290.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3523.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3523.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3276.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3276.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3520.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3523.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3523.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3523.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2290.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2290.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="894.2" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3523.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3526.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3398.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3401.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="788.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="776.0" y="1922.0" curvePoint="false"/>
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
 <arcpath id="000" x="3473.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3461.0" y="216.0" curvePoint="false"/>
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
 <arcpath id="030" x="776.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="788.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="126.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3614.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3626.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2308.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1313.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1306.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2914.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2902.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1318.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1306.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1827.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1824.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1308.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1306.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1438.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1435.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1294.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1306.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1306.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1313.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2308.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1306.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1318.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2902.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2914.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1306.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1303.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1671.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1674.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1306.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1298.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1536.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1542.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2315.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2302.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2914.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2906.8" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2307.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1827.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1830.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2287.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2008.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2011.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2292.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2302.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2315.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2307.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2906.8" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2914.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2283.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1677.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1674.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2295.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2297.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2150.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2147.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2326.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3171.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3174.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2914.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2911.6" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3186.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3174.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1827.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1836.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3166.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3174.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2636.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2639.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3176.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3174.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3174.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3171.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2326.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3174.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3186.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2911.6" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2914.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3174.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3162.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1683.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1674.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3174.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3181.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2764.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2761.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2312.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1804.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1797.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1890.8" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1115.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1115.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1295.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1295.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1295.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1295.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="1295.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="1295.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="730.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="730.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="995.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="995.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="2575.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="2575.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="2575.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="2575.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="2575.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="2575.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="2575.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="2575.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="2588.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="2588.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="1809.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="1797.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2147.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2144.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1799.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1797.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1438.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1441.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1797.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1797.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1804.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2312.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1797.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1809.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2588.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2588.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="2575.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="2575.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="2575.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="2575.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="2575.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="2575.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="2575.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="2575.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="995.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="995.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="730.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="730.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="1295.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="1295.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="1295.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="1295.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="1295.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="1295.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="1115.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="1115.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="1890.8" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="1898.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1797.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1794.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2005.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2008.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1797.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1789.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1542.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1542.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2302.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="925.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="913.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1886.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="145.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="145.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="145.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="145.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="145.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="145.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="145.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="145.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="310.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="310.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="310.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="310.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="430.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="430.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="430.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="430.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="430.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="430.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="430.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="430.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="810.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="810.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="901.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="913.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2147.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2138.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="920.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="913.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1674.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1665.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="905.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="913.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="913.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="925.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2302.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="913.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="901.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="810.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="810.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="430.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="430.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="430.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="430.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="430.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="430.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="430.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="430.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="310.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="310.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="310.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="310.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="145.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="145.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="145.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="145.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="145.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="145.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="145.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="145.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="1886.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="1898.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="913.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="915.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1999.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2008.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="913.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="910.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1818.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1827.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2319.1428571428573" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2655.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2658.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1895.6" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1250.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1250.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1405.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1405.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="1405.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="1405.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="810.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="810.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="1075.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="1075.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="2675.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="2675.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="2675.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="2675.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="2675.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="2675.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="2675.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="2675.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="2608.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="2608.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="2660.4" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="2658.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2147.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2156.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2650.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2658.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2636.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2633.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2665.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2658.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2658.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2655.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2319.1428571428573" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2658.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2660.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2608.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2608.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="2675.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="2675.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="2675.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="2675.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="2675.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="2675.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="2675.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="2675.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="1075.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="1075.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="810.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="810.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="1405.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="1405.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="1405.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="1405.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="1250.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="1250.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="1895.6" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="1898.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2658.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2646.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2017.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2008.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2658.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2670.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2758.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2761.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1542.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1548.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4046.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4052.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3604.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3604.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4052.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4052.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4052.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4046.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1548.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1542.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4052.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4058.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3736.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3736.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="891.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="2130.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="2130.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="2993.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="2993.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3401.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3392.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2999.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2993.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2322.5714285714284" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2987.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2993.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2993.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2993.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2130.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2130.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="891.8" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2993.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2999.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3392.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3401.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2993.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2993.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2455.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2446.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3473.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3485.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4092.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4098.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4098.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4098.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4098.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4098.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4098.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4092.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3485.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3473.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4098.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4104.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4209.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4209.0" y="185.0" curvePoint="false"/>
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
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="889.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="1655.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="1655.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="2121.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="2121.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1197.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2118.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2121.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2121.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2121.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1655.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1655.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="889.4" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2121.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2124.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1302.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1299.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1299.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1296.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1637.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1634.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1634.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1631.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1191.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11173.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11167.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4713.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4713.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1180.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1180.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="4707.0" y="1544.0" curvePoint="false"/>
 <arcpath id="004" x="4707.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="4713.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2446.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2446.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="4719.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="4713.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4713.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4713.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="11167.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="11173.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4713.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4707.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4707.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="1180.0" y="1544.0" curvePoint="false"/>
 <arcpath id="004" x="1180.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4713.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4713.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2302.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11173.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11173.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6261.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6261.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1196.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6255.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6261.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3401.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3401.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6267.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6261.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6261.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6261.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="11173.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="11173.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6261.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6255.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1196.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6261.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6261.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3276.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3276.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10863.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10860.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="5137.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="5134.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1278.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1278.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="5131.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="5134.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="788.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="788.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="5131.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="5134.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5134.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="5137.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="10860.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="10863.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5134.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="5131.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1278.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1278.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="1185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5134.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="5137.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="911.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10473.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10461.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4959.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4953.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1179.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1258.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1258.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1258.0" y="1760.0" curvePoint="false"/>
 <arcpath id="005" x="4947.0" y="1760.0" curvePoint="false"/>
 <arcpath id="006" x="4947.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="4953.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2305.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1268.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1268.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1268.0" y="1764.0" curvePoint="false"/>
 <arcpath id="005" x="4953.0" y="1764.0" curvePoint="false"/>
 <arcpath id="006" x="4953.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="4953.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="908.6" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="4956.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="4953.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4953.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4959.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="10461.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="10473.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4953.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4947.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="4947.0" y="1760.0" curvePoint="false"/>
 <arcpath id="003" x="1258.0" y="1760.0" curvePoint="false"/>
 <arcpath id="004" x="1258.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="1258.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="1179.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4953.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4953.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="4953.0" y="1764.0" curvePoint="false"/>
 <arcpath id="003" x="1268.0" y="1764.0" curvePoint="false"/>
 <arcpath id="004" x="1268.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="1268.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="2305.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4953.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4950.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="782.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="788.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8910.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8902.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5563.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1188.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5551.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3604.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3596.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5575.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1542.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1542.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5560.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2008.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2008.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5565.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5563.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5563.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5563.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="8902.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="8910.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5563.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5551.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1188.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5563.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5575.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3596.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3604.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5563.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5555.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1438.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1438.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5563.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5570.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2147.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2147.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8910.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8898.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5183.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5183.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1184.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5171.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5183.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3604.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3592.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5195.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5183.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1542.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1536.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5180.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5183.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1674.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1674.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5185.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5183.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5183.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5183.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="8898.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="8910.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5183.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5171.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1184.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5183.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5195.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3592.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3604.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5183.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5175.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1432.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1438.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5183.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5190.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1827.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1827.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8910.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8906.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5919.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5919.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1192.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5907.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5919.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3604.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3600.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5931.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5919.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1542.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1548.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5916.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5919.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2636.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2636.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="5921.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="5919.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5919.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5919.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="8906.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="8910.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5919.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5907.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1192.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5919.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5931.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3600.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3604.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5919.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5911.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1444.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1438.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5919.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5926.2" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2761.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2761.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8910.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8910.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6512.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6512.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1200.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6503.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6512.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3604.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3604.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6521.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6512.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3401.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3407.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6515.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6512.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6512.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6512.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="8910.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="8910.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6512.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6503.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1200.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6512.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6521.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3604.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3604.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6512.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="6509.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3282.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3276.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9606.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9600.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5898.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5898.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3736.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3736.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6738.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6738.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="5735.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="5735.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="5735.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="5735.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="5735.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="5735.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="5895.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="5898.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5898.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5898.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="9600.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="9606.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5898.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5901.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5880.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5880.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="5880.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="5880.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="5880.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="5880.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="6748.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="6748.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="3608.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="3604.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7596.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="7593.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="4673.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="4673.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1176.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1176.0" y="1540.0" curvePoint="false"/>
 <arcpath id="003" x="4655.0" y="1540.0" curvePoint="false"/>
 <arcpath id="004" x="4655.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="4655.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="4655.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="4655.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="4655.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="4655.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="4655.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="4655.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4480.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4480.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4480.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4480.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4673.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4673.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2446.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2440.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="4605.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="4605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="4605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="4605.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="4605.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="4605.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="4605.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4440.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4440.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4440.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4440.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4667.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4673.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4673.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="4673.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="7593.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="7596.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4673.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="4673.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="4480.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="4480.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="4480.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="4480.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="4655.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="4655.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="4655.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="4655.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="4655.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="4655.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="4655.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="4655.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="4655.0" y="1540.0" curvePoint="false"/>
 <arcpath id="015" x="1176.0" y="1540.0" curvePoint="false"/>
 <arcpath id="016" x="1176.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="1188.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4673.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="4679.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="4770.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="4770.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="4885.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="4885.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="5275.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="5275.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="5275.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="5275.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="5275.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="5275.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="5535.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="5535.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="2308.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8121.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="8112.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="8068.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="8068.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="8161.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="8161.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2914.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2920.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9483.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9483.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="9483.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="9483.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="9483.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="9483.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="9483.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="9483.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="8363.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="8363.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="8988.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="8988.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="8988.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="8988.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="8988.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="8988.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="8988.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="8988.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="8853.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="8853.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="8853.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="8853.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="8164.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="8161.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8161.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="8158.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="8218.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="8218.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="8456.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="8456.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8161.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="8164.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="8853.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="8853.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="8853.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="8853.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="8988.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="8988.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="8988.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="8988.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="8988.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="8988.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="8988.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="8988.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="8363.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="8363.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="9483.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="9483.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="9483.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="9483.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="9483.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="9483.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="9483.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="9483.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="2920.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="2914.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8456.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8456.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="8311.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="8311.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8311.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="8311.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="8311.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="8311.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8311.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="8311.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="8311.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="8311.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8311.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="8308.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="9943.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="9943.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8311.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="8314.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11138.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11138.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11138.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11132.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10348.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10348.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2446.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2452.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="10474.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="10474.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="10551.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="10551.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="10467.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="10467.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="10387.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="10387.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="10345.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="10348.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10348.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10351.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10508.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10508.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10348.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10345.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10387.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10387.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="10467.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="10467.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10551.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10551.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10474.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10474.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="2452.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="2446.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10508.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10508.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10508.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10508.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10508.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10511.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11173.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11173.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10508.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10505.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="10793.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="10793.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11173.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11179.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10946.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10943.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10793.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="10793.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10940.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10943.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2320.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="10940.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="10943.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10943.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10946.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11075.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11075.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11235.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11235.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="11275.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="11275.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="10965.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="10965.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="10917.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="10908.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10943.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10940.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2320.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11138.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11138.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10613.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10613.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2326.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11295.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11295.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="11371.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="11371.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="11195.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="11195.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="11195.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="11195.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="10616.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="10613.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10613.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10610.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10133.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10133.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10613.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10616.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11195.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11195.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="11195.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="11195.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="11371.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="11371.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="11295.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="11295.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="2326.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10133.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10136.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10269.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10269.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10269.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10269.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="10311.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="10311.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10311.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="10311.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10276.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10276.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10276.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10279.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10660.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10660.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10863.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10863.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10276.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10273.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10530.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10530.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10633.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10633.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10863.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10866.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10860.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10854.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10633.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10633.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10854.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10854.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2446.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2443.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="10848.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="10854.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10854.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10854.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="10815.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="10815.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="10899.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="10908.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10854.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10848.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2443.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="2446.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10133.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10130.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10053.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10053.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10053.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10053.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="10053.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="10053.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10053.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="10053.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10053.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10053.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10053.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10050.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10420.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10420.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="10476.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="10473.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10053.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10056.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10700.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10700.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11016.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11016.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10473.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10479.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10635.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10638.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11016.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11013.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="10641.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="10638.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="788.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="800.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="10635.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="10638.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10638.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10641.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="10855.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="10855.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="10905.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="10908.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10638.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="10635.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="800.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="788.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10473.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10485.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11063.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11063.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11016.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11019.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11069.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11063.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2446.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2449.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1769.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1769.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11057.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="11063.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11063.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11063.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="10925.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="10925.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="10911.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="10908.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11063.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11057.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1769.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1769.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2449.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="2446.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10908.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="10905.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="10721.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="10718.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="788.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="791.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="10715.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="10718.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10718.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="10718.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="10718.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="10718.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10718.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="10715.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="791.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="788.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10908.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="10911.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="11358.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="11358.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="902.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1950.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1950.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="11352.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="11358.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11358.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11364.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="11381.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="11381.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="11381.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="11381.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="11381.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="11381.0" y="1812.0" curvePoint="false"/>
 <arcpath id="008" x="11381.0" y="1756.0" curvePoint="false"/>
 <arcpath id="009" x="11381.0" y="1702.0" curvePoint="false"/>
 <arcpath id="010" x="11381.0" y="1646.0" curvePoint="false"/>
 <arcpath id="011" x="11381.0" y="1592.0" curvePoint="false"/>
 <arcpath id="012" x="11381.0" y="1536.0" curvePoint="false"/>
 <arcpath id="013" x="11381.0" y="1482.0" curvePoint="false"/>
 <arcpath id="014" x="11381.0" y="1426.0" curvePoint="false"/>
 <arcpath id="015" x="11381.0" y="1372.0" curvePoint="false"/>
 <arcpath id="016" x="11381.0" y="1316.0" curvePoint="false"/>
 <arcpath id="017" x="11381.0" y="1262.0" curvePoint="false"/>
 <arcpath id="018" x="11381.0" y="1206.0" curvePoint="false"/>
 <arcpath id="019" x="11381.0" y="1152.0" curvePoint="false"/>
 <arcpath id="020" x="11381.0" y="1096.0" curvePoint="false"/>
 <arcpath id="021" x="11381.0" y="1042.0" curvePoint="false"/>
 <arcpath id="022" x="11144.0" y="986.0" curvePoint="false"/>
 <arcpath id="023" x="11138.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11358.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11352.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1950.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1950.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="902.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10718.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="10718.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="10750.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="10753.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9943.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9943.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="9925.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="9925.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="9925.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="9925.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="9880.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="9880.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="9880.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="9880.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="9880.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="9880.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="10280.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="10280.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="10280.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="10280.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="10280.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="10280.0" y="1866.0" curvePoint="false"/>
 <arcpath id="018" x="10620.0" y="1922.0" curvePoint="false"/>
 <arcpath id="019" x="10620.0" y="1976.0" curvePoint="false"/>
 <arcpath id="020" x="10620.0" y="2032.0" curvePoint="false"/>
 <arcpath id="021" x="10620.0" y="2086.0" curvePoint="false"/>
 <arcpath id="022" x="10881.0" y="2142.0" curvePoint="false"/>
 <arcpath id="023" x="10881.0" y="2196.0" curvePoint="false"/>
 <arcpath id="024" x="10839.0" y="2252.0" curvePoint="false"/>
 <arcpath id="025" x="10839.0" y="2306.0" curvePoint="false"/>
 <arcpath id="026" x="10756.0" y="2362.0" curvePoint="false"/>
 <arcpath id="027" x="10753.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10753.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="10753.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="8058.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="8046.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8456.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8450.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="7622.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="7622.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7622.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="7622.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="7805.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="7805.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7805.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="7805.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="7575.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="7575.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7575.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7578.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7813.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7813.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="7993.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="7993.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="8980.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="8980.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="9008.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="9008.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="8916.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="8910.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7575.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7572.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7486.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7486.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8910.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8922.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8947.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8944.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7486.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="7486.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="7853.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="7853.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="7738.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="7738.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="7738.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="7738.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="8872.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="8872.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="8941.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="8944.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3081.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3090.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8941.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8944.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8944.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8947.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="7573.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="7573.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="7573.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="7573.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="7768.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="7768.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="7958.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="7958.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="7958.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="7958.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="8143.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="8143.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="8143.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="8143.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="8143.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="8143.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="8043.6" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="8046.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8944.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8941.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3090.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3081.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8456.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8462.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="9504.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="9504.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9504.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="9504.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="9398.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="9398.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9398.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="9398.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="9211.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="9211.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9211.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="9214.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="9603.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="9606.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9211.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="9208.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="9141.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="9141.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9606.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9612.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="8990.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="8987.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9141.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9141.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="8984.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="8987.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3604.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3616.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3616.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="9748.0" y="1552.0" curvePoint="false"/>
 <arcpath id="004" x="9748.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="9748.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="9748.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="9748.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="9748.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="9748.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="9748.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="9748.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="8990.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="8987.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8987.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="8984.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="8674.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="8674.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8987.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="8990.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="9748.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="9748.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="9748.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="9748.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="9748.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="9748.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="9748.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="9748.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="9748.0" y="1552.0" curvePoint="false"/>
 <arcpath id="011" x="3616.0" y="1552.0" curvePoint="false"/>
 <arcpath id="012" x="3616.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="3604.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8674.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="8674.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="8681.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="8681.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8681.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="8684.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="8910.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="8910.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8681.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="8678.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="8541.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="8541.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8910.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8918.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8619.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8616.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8541.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8541.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8613.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8616.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3081.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3084.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8613.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8616.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8616.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8619.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="7388.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="7388.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="7388.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="7388.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="7388.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="7388.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="7813.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="7813.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="7773.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="7773.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="7773.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="7773.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="7773.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="7773.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="7773.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="7773.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="8038.8" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="8046.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8616.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8613.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3084.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3081.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8121.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="8118.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="8403.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="8403.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="8496.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="8496.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1898.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="8493.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="8496.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8496.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="8499.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="7283.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="7283.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="7301.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="7301.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8496.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="8493.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1898.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1898.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7301.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="7301.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="7301.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="7301.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7301.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="7304.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="7596.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="7596.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7301.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="7298.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="7261.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="7261.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7596.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="7599.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="7264.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="7261.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7261.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="7261.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="7258.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="7261.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2314.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2314.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="9240.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="9240.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="8882.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="8882.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="8998.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="8998.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="8970.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="8970.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="7923.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="7923.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="7803.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="7803.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="7264.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="7261.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7261.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7258.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7001.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7001.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7261.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7264.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7803.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7803.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="7923.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="7923.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="8970.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="8970.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="8998.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="8998.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="8882.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="8882.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="9240.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="9240.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="2314.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="2314.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7001.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="7001.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="7001.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="7001.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7001.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="7004.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="7269.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="7269.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="7108.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="7108.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="7108.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="7108.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="7108.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="7108.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="7668.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="7668.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="10470.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="10473.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7001.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="6998.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="7001.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="7001.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10473.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10473.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="7524.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="7521.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7001.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="7004.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="7043.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="7043.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="7043.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="7043.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="7043.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="7043.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="7503.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="7503.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="7503.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="7503.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="7518.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="7521.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="788.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="794.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="7518.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="7521.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7521.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7524.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="8028.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="8028.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="8028.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="8028.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="8183.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="8183.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="8183.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="8183.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="8183.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="8183.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="8048.4" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="8046.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7521.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7518.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="794.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="788.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10473.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="10467.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6922.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="6916.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7001.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="6998.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="6933.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="6933.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="6933.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="6933.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="6933.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="6933.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="6933.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="6933.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="6933.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="6933.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="6916.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="6916.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2446.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2437.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="6910.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="6916.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6916.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6916.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="6898.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="6898.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="7703.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="7703.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="7703.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="7703.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="7703.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="7703.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="7703.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="7703.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="8034.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="8046.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6916.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6910.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="2437.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="2446.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8121.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="8124.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="9338.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="9338.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="9251.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="9251.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2308.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2308.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="9248.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="9251.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9251.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="9254.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="9193.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="9193.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="9106.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="9106.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9251.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="9248.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2308.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2308.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9106.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="9106.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="9176.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="9176.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9176.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="9179.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="9701.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="9701.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="9628.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="9628.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="9609.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="9606.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9176.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="9173.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="9056.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="9056.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9606.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9606.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="8669.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="8666.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9056.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="9056.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="9038.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="9038.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="9038.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="9038.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="8663.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="8666.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3604.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3612.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3612.0" y="1548.0" curvePoint="false"/>
 <arcpath id="003" x="9703.0" y="1548.0" curvePoint="false"/>
 <arcpath id="004" x="9703.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="9703.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="9703.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="9703.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="9703.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="9703.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="9703.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="9703.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="8669.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="8666.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8666.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="8663.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="8346.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="8346.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8666.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="8669.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="9703.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="9703.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="9703.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="9703.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="9703.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="9703.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="9703.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="9703.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="9703.0" y="1548.0" curvePoint="false"/>
 <arcpath id="011" x="3612.0" y="1548.0" curvePoint="false"/>
 <arcpath id="012" x="3612.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="3604.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8346.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="8346.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="8346.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="8346.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8346.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="8349.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="8904.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="8910.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8346.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="8343.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="7941.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="7941.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8910.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="8914.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7982.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7976.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7941.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="7941.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7976.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7976.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2447.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2441.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="535.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="535.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="535.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="535.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="535.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="535.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="495.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="495.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="580.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="580.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="810.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="810.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="640.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="640.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="640.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="640.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="935.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="935.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="7970.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="7976.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7976.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7976.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="8648.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="8648.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="8718.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="8718.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="8718.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="8718.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="8438.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="8438.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="8438.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="8438.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="8253.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="8253.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="8253.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="8253.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="8253.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="8253.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="8053.2" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="8046.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7976.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7970.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="935.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="935.0" y="1372.0" curvePoint="false"/>
 <arcpath id="004" x="640.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="640.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="640.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="640.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="810.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="810.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="580.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="580.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="495.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="495.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="535.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="535.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="535.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="535.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="535.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="535.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="2441.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="2447.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8046.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8043.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="7909.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="7906.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="788.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="785.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="695.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="695.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="695.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="695.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="695.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="695.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="695.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="695.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="695.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="695.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="7903.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="7906.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7906.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="7906.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="7906.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="7906.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7906.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="7903.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="695.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="695.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="695.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="695.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="695.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="695.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="695.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="695.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="695.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="695.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="785.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="788.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8046.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8049.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="8666.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="8666.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="899.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="896.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1695.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1695.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1540.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1540.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="1540.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="1540.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="1540.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="1540.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="1540.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="1540.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="8660.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="8666.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8666.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="8672.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="11533.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="11533.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="11533.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="11533.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="11533.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="11533.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="11533.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="11533.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="11533.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="11533.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="11533.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="11533.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="11533.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="11533.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="11533.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="11533.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="11533.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="11533.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="11533.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="11533.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="11533.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="11533.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="11533.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="11533.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="11533.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="11533.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="11533.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="11533.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="11533.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="11533.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="11533.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="11533.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="11533.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="11533.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="11533.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="11533.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="11533.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="11533.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="11533.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="11533.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="11533.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="11533.0" y="272.0" curvePoint="false"/>
 <arcpath id="044" x="11533.0" y="216.0" curvePoint="false"/>
 <arcpath id="045" x="11533.0" y="162.0" curvePoint="false"/>
 <arcpath id="046" x="8130.0" y="106.0" curvePoint="false"/>
 <arcpath id="047" x="8121.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8666.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="8660.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1540.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1540.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1540.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1540.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="1540.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="1540.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="1540.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="1540.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="1695.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="1695.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="896.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="899.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7906.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7906.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6859.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6856.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6856.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6856.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6838.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6838.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="6838.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="6838.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="6838.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="6838.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="6838.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="6838.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="6838.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="6838.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="6838.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="6838.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="6838.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="6838.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="6838.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="6838.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="6838.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="6838.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="6838.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="6838.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="6838.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="6838.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="6838.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="6838.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="6838.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="6838.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="6838.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="6838.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="6838.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="6838.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="6838.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="6838.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="6838.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="6838.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="6838.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="6838.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="6838.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="6838.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="6838.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="6838.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="6838.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="6838.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="6838.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="6838.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="6838.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="6838.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="6838.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="6838.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="6853.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="6856.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to plan.done" source="BallInterception.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6856.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6856.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="6856.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="6856.0" y="2935.0" curvePoint="false"/>
</arc>
</net>
</pnml>
