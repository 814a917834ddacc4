<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.BallInterception" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="4462.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="4580.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="2548.0" y="390.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="2701.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="4500.0" y="1600.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="4667.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="4288.0" y="390.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="4427.0" y="390.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="2668.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="2772.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="1408.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="1547.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="3888.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="4041.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="4222.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="4347.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="4128.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="4281.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="3478.0" y="1600.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="3603.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="2904.0" y="1600.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="3036.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="1808.0" y="1930.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="1919.0" y="1930.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="1714.0" y="1600.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="1846.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="5388.0" y="170.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="5499.0" y="170.0"/></graphics>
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
 <graphics><position x="3228.0" y="1600.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="3339.0" y="1600.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="11569.0" y="1380.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="11606.0" y="1710.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="11769.0" y="1710.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="12089.0" y="1380.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="11309.0" y="940.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="11664.0" y="720.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="9289.0" y="60.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="13349.0" y="60.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="9489.0" y="2920.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="11249.0" y="2700.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="12009.0" y="2480.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="11409.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="9489.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="9409.0" y="940.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="10469.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="11109.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="11229.0" y="2040.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="10829.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="11189.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="9549.0" y="1160.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="9549.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="11129.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="10569.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="11359.0" y="1710.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="12215.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="11969.0" y="940.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="10529.0" y="720.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="12349.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="10622.0" y="940.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="12729.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="11765.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="11521.0" y="940.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="11329.0" y="720.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="11829.0" y="1160.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="12107.0" y="500.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="13389.0" y="1160.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="11873.0" y="720.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="13729.0" y="1380.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="OpponentAttacks">
 <graphics><position x="3999.0" y="1710.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="4333.0" y="1710.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="3811.0" y="1710.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="4859.0" y="500.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="4448.0" y="500.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="4664.0" y="500.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="2188.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="3623.0" y="1710.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="68.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="4868.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="2208.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="4519.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="1408.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="3086.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="2751.0" y="1710.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="2591.0" y="1710.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="4152.0" y="1710.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="5388.0" y="280.0"/></graphics>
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
 <graphics><position x="3449.0" y="1710.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="5196.0" y="1710.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="7724.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="8958.0" y="1490.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="7538.0" y="1820.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="7740.0" y="1820.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="7358.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="8236.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="8616.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="7992.0" y="1490.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="5718.0" y="1050.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="7458.0" y="830.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="11716.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="9489.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="9489.0" y="830.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="10786.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="11229.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="11189.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="10549.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="9549.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="9549.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="11325.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="10569.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="10569.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="11109.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="11799.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="11109.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="11809.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="11109.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="11989.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="11989.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="12389.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="10529.0" y="610.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="10529.0" y="830.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="11429.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="11949.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="12729.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="11409.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="11329.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="11329.0" y="830.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="11746.0" y="1050.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="11534.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="12749.0" y="1820.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="12989.0" y="280.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="11650.0" y="610.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="12018.0" y="1050.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="12909.0" y="1270.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="13769.0" y="1490.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="11249.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="12129.0" y="2590.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="9489.0" y="2810.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1929.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3145.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3145.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4014.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4014.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4682.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4685.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4023.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4014.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4303.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4300.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4285.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4285.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="4425.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="4425.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="4425.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="4425.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="4425.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="4425.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="4425.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="4425.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="4425.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="4425.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="4425.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="4425.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="4105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="4105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3805.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3805.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3805.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3805.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3805.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3805.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="4011.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="4014.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4014.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4014.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3145.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3145.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1929.2" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4014.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4017.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4512.6" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4515.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4014.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4005.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3783.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3783.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3765.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3765.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3765.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3765.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3325.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3325.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="4085.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="4085.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4365.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4365.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4365.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4365.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4365.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4365.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4365.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4365.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4365.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4365.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="4245.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="4245.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4436.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4442.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4515.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4517.4" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4345.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3618.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3627.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4339.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1934.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3225.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3225.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4348.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4296.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4308.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4905.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4905.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4905.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4905.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5002.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5002.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="4645.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="4645.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="4645.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="4645.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4645.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4645.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4645.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4645.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4645.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4645.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="4645.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="4645.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4305.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4305.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4085.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4085.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="4085.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="4085.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="4859.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="4859.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="4351.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="4348.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4345.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4517.4" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4515.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4339.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3627.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3618.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4348.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3225.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3225.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1934.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4348.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4357.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4869.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4869.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="4125.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="4125.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="4125.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="4125.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="4345.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="4345.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="4685.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="4685.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4685.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4685.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4685.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4685.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4685.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4685.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4685.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4685.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4685.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4685.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="5012.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="5012.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4945.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4945.0" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="4945.0" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="4945.0" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="4150.2" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="4143.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4143.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4140.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3625.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3625.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4065.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4065.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4065.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4065.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="4065.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="4065.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="4065.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="4065.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4065.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4065.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4065.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4065.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4065.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4065.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="3785.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="3785.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="3045.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="3045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="3605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="3605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="3605.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="3605.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="3773.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="3773.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="3828.4" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="3826.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3618.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3615.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3814.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3826.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1926.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3826.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3826.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2716.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2710.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4025.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4025.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="4025.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="4025.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="4025.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="4025.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="4025.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="4025.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="4025.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="4025.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="4025.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="4025.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="3745.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="3745.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="3005.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="3005.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="3565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="3565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="3565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="3565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3763.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3763.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="3823.6" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="3826.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4515.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4507.8" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3833.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3826.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3826.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3828.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3773.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3773.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3605.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3605.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="3045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="3045.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3785.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3785.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="4065.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="4065.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="4065.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="4065.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="4065.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="4065.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="4065.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="4065.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="4065.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="4065.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="4065.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="4065.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="4065.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="4065.0" y="382.0" curvePoint="false"/>
 <arcpath id="026" x="3625.0" y="326.0" curvePoint="false"/>
 <arcpath id="027" x="3625.0" y="272.0" curvePoint="false"/>
 <arcpath id="028" x="4140.6" y="216.0" curvePoint="false"/>
 <arcpath id="029" x="4143.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3826.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3814.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3615.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3618.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3826.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3826.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1926.8" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3826.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3818.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3753.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3753.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="3265.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="3265.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="3265.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="3265.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="2965.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="2965.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="3545.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="3545.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="3825.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="3825.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="3825.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="3825.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="3825.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="3825.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="3825.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="3825.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="3825.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="3825.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="3825.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="3825.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2565.4" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2563.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3826.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3838.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4679.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4682.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4143.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4145.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4625.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4625.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4625.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4880.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4874.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3618.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3612.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3725.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3725.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3725.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3725.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3285.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3285.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="4045.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="4045.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4325.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4325.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4325.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4325.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4325.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4325.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="4325.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="4325.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4325.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4325.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="4871.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="4874.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1938.8" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3305.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3305.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4486.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4486.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="4889.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="4889.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="4205.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="4205.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="4205.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="4205.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="4425.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="4425.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="4765.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="4765.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="4765.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="4765.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="4765.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="4765.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="4765.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="4765.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="4765.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="4765.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="4765.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="4765.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="4877.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="4874.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4595.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4595.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4585.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4585.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4611.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4611.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4874.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4874.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2575.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4862.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4874.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4874.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4880.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4625.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="4625.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="4625.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4145.4" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4143.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4874.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4871.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4325.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4325.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4325.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4325.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4325.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4325.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4325.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4325.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4325.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4325.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4045.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4045.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3285.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3285.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3725.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3725.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3725.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3725.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3612.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3618.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4874.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4877.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4765.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4765.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4765.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4765.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4765.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4765.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4765.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4765.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4765.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4765.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4765.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4765.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4425.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4425.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4205.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4205.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4205.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4205.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4889.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4889.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="4486.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="4486.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3305.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3305.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="1938.8" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4874.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4886.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4665.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4665.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="4665.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="4665.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4477.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4477.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4874.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4868.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2722.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2716.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4296.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4296.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4325.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4325.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4591.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4591.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4469.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4463.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1936.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3265.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3265.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4476.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4476.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="4879.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="4879.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="4165.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="4165.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="4165.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="4165.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="4385.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="4385.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="4725.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="4725.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="4725.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="4725.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="4725.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="4725.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="4725.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="4725.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="4725.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="4725.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="4725.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="4725.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="4469.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="4463.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4682.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4673.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3645.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3645.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3645.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3645.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="3085.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="3085.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="3965.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="3965.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4245.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4245.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4245.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4245.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4245.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4245.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="4245.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="4245.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4245.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4245.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="4457.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="4463.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2570.2" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4457.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4463.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4463.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4469.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4591.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4591.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="4325.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="4325.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4296.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4296.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4463.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4469.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4725.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4725.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4725.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4725.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4725.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4725.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4725.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4725.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4725.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4725.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4725.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4725.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4385.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4385.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4165.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4165.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4165.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4165.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4879.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4879.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="4476.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="4476.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3265.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3265.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="1936.4" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4463.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4463.0" y="546.0" curvePoint="false"/>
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
 <arcpath id="014" x="4265.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4265.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4045.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4045.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4045.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4045.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4515.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4515.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4463.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4463.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="2716.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="2716.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4296.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4302.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4545.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4545.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4601.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4601.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4685.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4679.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1941.2" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3345.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3345.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4496.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4496.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="4899.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="4899.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="4425.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="4425.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="4425.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="4425.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="4625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="4625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="5085.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="5085.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="5085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="5085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="5085.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="5085.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="5085.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="5085.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="5085.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="5085.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="5085.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="5085.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="4685.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="4679.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4442.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4442.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4679.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4679.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4515.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4509.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3965.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3965.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3965.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3965.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="4185.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="4185.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="4565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="4565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="4565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="4565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="4565.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="4565.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="4565.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="4565.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="4565.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="4565.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="4565.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="4565.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="4679.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="4679.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4679.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4685.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4601.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4601.0" y="382.0" curvePoint="false"/>
 <arcpath id="004" x="4545.0" y="326.0" curvePoint="false"/>
 <arcpath id="005" x="4545.0" y="272.0" curvePoint="false"/>
 <arcpath id="006" x="4302.0" y="216.0" curvePoint="false"/>
 <arcpath id="007" x="4296.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4679.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4685.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="5085.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="5085.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="5085.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="5085.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="5085.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="5085.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="5085.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="5085.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="5085.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="5085.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="5085.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="5085.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="4625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="4625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="4425.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="4425.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="4425.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="4425.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4899.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4899.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="4496.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="4496.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3345.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3345.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="1941.2" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4679.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4673.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="4306.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="4303.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4679.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4673.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4285.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4285.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="4285.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="4285.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="4285.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="4285.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="4285.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="4285.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="4285.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="4285.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="4005.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="4005.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3125.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3125.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3685.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3685.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3685.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3685.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="4679.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="4682.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3493.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3487.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="3185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="3185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="3185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="2645.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="2645.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="1925.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="1925.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="2845.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="2845.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="2845.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="2845.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="2845.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="2845.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="2845.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="2845.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="2845.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="2845.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="2845.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="2845.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="2285.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="2285.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="2203.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="2203.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4143.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4135.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2200.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2203.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2203.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2285.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2285.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="2845.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="2845.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="2845.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="2845.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="2845.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="2845.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2845.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2845.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="2845.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="2845.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="2845.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="2845.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="1925.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="1925.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="2645.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="2645.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="3185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="3185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="3185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="3185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="3487.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="3493.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2203.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2206.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4290.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4296.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1924.4" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3065.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3065.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3638.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3638.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3493.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3493.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3635.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3638.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3638.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3638.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3065.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3065.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1924.4" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3638.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3641.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3609.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3618.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1811.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="1592.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="1536.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="1482.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="1426.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="1372.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="1316.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="1262.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="1206.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="1152.0" curvePoint="false"/>
 <arcpath id="016" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="017" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="018" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="019" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="020" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="021" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="022" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="023" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="024" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="025" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="026" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="027" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="028" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="029" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="030" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="031" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4143.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4131.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="80.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="65.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="65.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="65.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="65.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="65.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="65.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="65.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="65.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="65.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="65.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="65.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="65.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="1811.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="1823.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="86.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4284.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4296.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2931.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4880.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4515.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4527.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4895.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4056.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4065.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4890.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2686.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4871.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4883.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4880.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2931.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4895.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4527.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4515.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4885.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3912.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3903.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4883.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4875.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2793.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2787.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2910.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2220.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2223.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4515.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4503.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2235.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2223.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4056.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4047.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2230.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2223.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1420.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2211.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2223.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2223.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2220.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2910.4285714285716" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2223.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2235.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4503.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4515.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2223.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2225.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3894.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3903.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2223.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2215.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1559.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1562.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2927.5714285714284" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4522.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4534.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4515.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4522.2" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4546.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4534.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4056.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4059.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4531.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4534.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4237.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4240.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4536.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4534.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4534.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4522.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2927.5714285714284" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4534.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4546.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4522.2" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4515.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4534.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4526.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3906.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3903.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4534.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4541.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4365.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4362.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2907.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1435.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2551.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="105.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="105.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="105.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="105.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="1411.0" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="1423.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1562.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1553.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1420.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2680.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1425.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1435.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2907.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1411.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="105.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="105.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2551.0" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2563.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1415.8" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1414.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1430.2" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2781.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2787.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2920.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3098.6" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2560.6" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2505.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2505.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="2425.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="2425.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2365.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2365.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="2365.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="2365.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="2325.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="2325.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="2325.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="2325.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="1765.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="1765.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="2445.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="2445.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="2445.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="2445.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="2545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="2545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="3193.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="3193.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="3103.4" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="3101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1562.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1571.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3093.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3903.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3900.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3108.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3101.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3098.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2920.714285714286" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3103.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3193.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3193.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="2545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="2545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="2445.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="2445.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="2445.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="2445.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="1765.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="1765.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="2325.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="2325.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="2325.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="2325.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="2365.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="2365.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="2365.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="2365.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="2425.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="2425.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="2505.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="2505.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2560.6" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2563.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3089.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1432.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3101.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3113.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4053.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4056.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2917.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2768.4" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2766.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2555.8" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1165.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1165.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1205.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1205.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1205.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1205.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="1205.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="1205.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="1145.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="1145.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="1325.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="1325.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="1005.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="1005.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="1805.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="1805.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="2085.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="2085.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="2125.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="2125.0" y="1536.0" curvePoint="false"/>
 <arcpath id="022" x="2003.0" y="1592.0" curvePoint="false"/>
 <arcpath id="023" x="2003.0" y="1646.0" curvePoint="false"/>
 <arcpath id="024" x="2763.6" y="1702.0" curvePoint="false"/>
 <arcpath id="025" x="2766.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1562.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1565.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2758.8" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2766.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4237.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4234.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2773.2" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2766.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2766.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2768.4" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2917.285714285714" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2766.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2763.6" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2003.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2003.0" y="1592.0" curvePoint="false"/>
 <arcpath id="004" x="2125.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="2125.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="2085.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="2085.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="1805.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="1805.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="1005.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="1005.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="1325.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="1325.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="1145.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="1145.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="1205.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="1205.0" y="822.0" curvePoint="false"/>
 <arcpath id="018" x="1205.0" y="766.0" curvePoint="false"/>
 <arcpath id="019" x="1205.0" y="712.0" curvePoint="false"/>
 <arcpath id="020" x="1205.0" y="656.0" curvePoint="false"/>
 <arcpath id="021" x="1205.0" y="602.0" curvePoint="false"/>
 <arcpath id="022" x="1165.0" y="546.0" curvePoint="false"/>
 <arcpath id="023" x="1165.0" y="492.0" curvePoint="false"/>
 <arcpath id="024" x="2555.8" y="436.0" curvePoint="false"/>
 <arcpath id="025" x="2563.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2766.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2754.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1426.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2766.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2778.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="4359.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="4362.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2787.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2787.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2612.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2606.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1729.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1729.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2600.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2606.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2606.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2612.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="2787.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="2787.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2606.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2606.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="1861.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="1861.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1931.6" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="4167.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="4167.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3618.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3621.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4173.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4167.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2924.1428571428573" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4161.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4167.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4167.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4167.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1931.6" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4167.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4173.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3621.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3618.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4167.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4167.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3054.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3051.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4143.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4155.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5397.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5403.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5403.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5403.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5403.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5403.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5403.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5397.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="4155.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="4143.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5403.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5409.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="5514.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="5514.0" y="185.0" curvePoint="false"/>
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
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1922.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="3025.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="3025.0" y="1812.0" curvePoint="false"/>
 <arcpath id="004" x="3464.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="3464.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3246.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="3461.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3464.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3464.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3464.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3025.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3025.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="1922.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3464.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="3467.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3351.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3354.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3354.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3357.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="5214.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5211.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5211.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5208.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="3252.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11584.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11578.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7739.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7739.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3235.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7745.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7739.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3051.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3051.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3051.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="7739.0" y="1544.0" curvePoint="false"/>
 <arcpath id="004" x="7739.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="7739.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7739.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7739.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="11578.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="11584.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7739.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7745.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3235.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7739.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7733.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2907.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11584.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11584.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8973.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8973.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3255.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8967.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8973.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3618.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3624.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8979.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8973.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8973.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8973.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="11584.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="11584.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8973.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8967.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3255.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8973.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8973.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3499.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3493.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11621.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11618.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="7556.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="7553.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3234.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2165.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2165.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="7550.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="7553.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1817.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="7550.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="7553.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7553.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7556.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="11618.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="11621.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7553.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7550.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2165.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2165.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="3234.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7553.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7556.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1943.6" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11784.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11772.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="7761.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="7755.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3240.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2578.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2578.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="2578.0" y="1764.0" curvePoint="false"/>
 <arcpath id="005" x="7755.0" y="1764.0" curvePoint="false"/>
 <arcpath id="006" x="7755.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="7755.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2913.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2568.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2568.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="2568.0" y="1760.0" curvePoint="false"/>
 <arcpath id="005" x="7749.0" y="1760.0" curvePoint="false"/>
 <arcpath id="006" x="7749.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="7755.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1946.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="7758.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="7755.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7755.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7761.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="11772.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="11784.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7755.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7755.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="7755.0" y="1764.0" curvePoint="false"/>
 <arcpath id="003" x="2578.0" y="1764.0" curvePoint="false"/>
 <arcpath id="004" x="2578.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="2578.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="3240.0" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7755.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7749.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="7749.0" y="1760.0" curvePoint="false"/>
 <arcpath id="003" x="2568.0" y="1760.0" curvePoint="false"/>
 <arcpath id="004" x="2568.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="2568.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="2913.8571428571427" y="1646.0" curvePoint="false"/>
 <arcpath id="007" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7755.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7752.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1823.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1823.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12092.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="7373.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="7373.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3231.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7385.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7373.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1729.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1721.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7370.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7373.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2787.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2781.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7380.2" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7373.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1423.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7361.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="7373.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7373.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7373.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12092.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7373.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7385.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3231.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7373.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7370.6" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1721.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1729.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7373.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7375.4" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2677.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7373.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7365.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1562.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1562.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12100.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8251.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8251.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3243.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8253.4" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8251.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1729.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1729.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8239.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8251.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2787.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2787.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8248.6" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8251.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3903.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3903.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8258.2" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8251.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8251.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8251.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12100.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8251.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8253.4" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3243.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8251.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8239.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1729.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1729.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8251.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8243.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2683.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8251.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8263.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4056.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4056.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12104.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8631.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8631.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3251.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3251.0" y="1560.0" curvePoint="false"/>
 <arcpath id="003" x="8633.4" y="1560.0" curvePoint="false"/>
 <arcpath id="004" x="8633.4" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="8631.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1729.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1733.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8619.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8631.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2787.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2793.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2793.0" y="1556.0" curvePoint="false"/>
 <arcpath id="003" x="8628.6" y="1556.0" curvePoint="false"/>
 <arcpath id="004" x="8628.6" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="8631.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4237.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4237.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8638.2" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8631.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8631.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8631.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12104.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8631.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8633.4" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="8633.4" y="1560.0" curvePoint="false"/>
 <arcpath id="003" x="3251.0" y="1560.0" curvePoint="false"/>
 <arcpath id="004" x="3251.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8631.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8619.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1733.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1729.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8631.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8623.8" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="8623.8" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="2689.0" y="1552.0" curvePoint="false"/>
 <arcpath id="004" x="2689.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="2683.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8631.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8643.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4362.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4362.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12096.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="8007.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="8007.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3239.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8004.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8007.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1729.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1725.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="7998.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8007.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3618.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3618.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="8016.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="8007.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8007.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="12096.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8004.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3239.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="7998.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1725.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1729.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="8010.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3493.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3493.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11324.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11318.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5733.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5733.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1861.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1861.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="6655.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="6655.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="6655.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="6655.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="6655.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="6655.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="5795.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="5795.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="5730.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="5733.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5733.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5733.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="11318.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="11324.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5733.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5736.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5835.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5835.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="6695.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="6695.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="6695.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="6695.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="6695.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="6695.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="1717.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="1729.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11679.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11676.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="7473.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="7473.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3247.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3247.0" y="1548.0" curvePoint="false"/>
 <arcpath id="003" x="8603.0" y="1548.0" curvePoint="false"/>
 <arcpath id="004" x="8603.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="8603.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="7835.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="7835.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="7835.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="7835.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="7115.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="7115.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="7675.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="7675.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="7675.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="7675.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="7479.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="7473.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3051.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3045.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3045.0" y="1540.0" curvePoint="false"/>
 <arcpath id="003" x="7711.0" y="1540.0" curvePoint="false"/>
 <arcpath id="004" x="7711.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="7711.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="7535.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="7535.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="7535.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="7535.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="6915.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="6915.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="6755.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="6755.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="6615.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="6615.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="7467.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="7473.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7473.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7473.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="11676.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="11679.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7473.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7479.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7675.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7675.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="7675.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="7675.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="7115.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="7115.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="7835.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="7835.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="7835.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="7835.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="8603.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="8603.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="8603.0" y="1548.0" curvePoint="false"/>
 <arcpath id="015" x="3247.0" y="1548.0" curvePoint="false"/>
 <arcpath id="016" x="3247.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="3243.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7473.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="7473.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="7595.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="7595.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="7595.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="7595.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="7035.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="7035.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="7715.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="7715.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="7715.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="7715.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="7979.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="7979.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="2913.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13364.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="13361.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="11666.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="11666.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="11731.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="11731.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4515.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4521.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="13186.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="13186.0" y="1482.0" curvePoint="false"/>
 <arcpath id="004" x="13186.0" y="1426.0" curvePoint="false"/>
 <arcpath id="005" x="13186.0" y="1372.0" curvePoint="false"/>
 <arcpath id="006" x="13406.0" y="1316.0" curvePoint="false"/>
 <arcpath id="007" x="13406.0" y="1262.0" curvePoint="false"/>
 <arcpath id="008" x="13726.0" y="1206.0" curvePoint="false"/>
 <arcpath id="009" x="13726.0" y="1152.0" curvePoint="false"/>
 <arcpath id="010" x="13726.0" y="1096.0" curvePoint="false"/>
 <arcpath id="011" x="13726.0" y="1042.0" curvePoint="false"/>
 <arcpath id="012" x="13726.0" y="986.0" curvePoint="false"/>
 <arcpath id="013" x="13726.0" y="932.0" curvePoint="false"/>
 <arcpath id="014" x="13726.0" y="876.0" curvePoint="false"/>
 <arcpath id="015" x="13726.0" y="822.0" curvePoint="false"/>
 <arcpath id="016" x="13726.0" y="766.0" curvePoint="false"/>
 <arcpath id="017" x="13726.0" y="712.0" curvePoint="false"/>
 <arcpath id="018" x="13726.0" y="656.0" curvePoint="false"/>
 <arcpath id="019" x="13726.0" y="602.0" curvePoint="false"/>
 <arcpath id="020" x="13586.0" y="546.0" curvePoint="false"/>
 <arcpath id="021" x="13586.0" y="492.0" curvePoint="false"/>
 <arcpath id="022" x="13486.0" y="436.0" curvePoint="false"/>
 <arcpath id="023" x="13486.0" y="382.0" curvePoint="false"/>
 <arcpath id="024" x="11734.0" y="326.0" curvePoint="false"/>
 <arcpath id="025" x="11731.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11731.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11728.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11406.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11406.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="11424.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="11424.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11731.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11734.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="13486.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="13486.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="13586.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="13586.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="13726.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="13726.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="13726.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="13726.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="13726.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="13726.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="13726.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="13726.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="13726.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="13726.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="13726.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="13726.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="13406.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="13406.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="13186.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="13186.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="13186.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="13186.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="4521.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="4515.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11424.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11418.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="9504.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="9504.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9504.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="9504.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="9504.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="9504.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9504.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="9504.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="9504.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="9504.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9504.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="9501.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="9424.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="9424.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9504.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="9507.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10484.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10484.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10484.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10484.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10801.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10801.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3051.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3057.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="3057.0" y="1572.0" curvePoint="false"/>
 <arcpath id="003" x="11486.0" y="1572.0" curvePoint="false"/>
 <arcpath id="004" x="11486.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="11486.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="11479.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="11479.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="11146.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="11146.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="10346.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="10346.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="10798.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="10801.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10801.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10804.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10844.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10844.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10801.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10798.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10346.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10346.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="11146.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="11146.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="11479.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="11479.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="11486.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="11486.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="11486.0" y="1572.0" curvePoint="false"/>
 <arcpath id="011" x="3057.0" y="1572.0" curvePoint="false"/>
 <arcpath id="012" x="3057.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="3051.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10844.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="10844.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11244.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11244.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11244.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11247.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11584.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11584.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11244.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11241.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="11204.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="11204.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11584.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11590.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11207.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11204.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11204.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="11204.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="11201.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="11204.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2919.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="11201.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="11204.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11204.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11207.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10546.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10546.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11756.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11756.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="12026.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="12026.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11506.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11506.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="11253.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="11244.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11204.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="11201.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2919.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10484.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10478.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10564.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10564.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2925.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2925.0" y="1576.0" curvePoint="false"/>
 <arcpath id="003" x="11626.0" y="1576.0" curvePoint="false"/>
 <arcpath id="004" x="11626.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="11626.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="11526.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="11526.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="11526.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="11526.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="11126.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="11126.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="10567.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="10564.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10564.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10561.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="9564.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="9564.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10564.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="10567.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11126.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11126.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="11526.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="11526.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="11526.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="11526.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="11626.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="11626.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="11626.0" y="1576.0" curvePoint="false"/>
 <arcpath id="011" x="2925.0" y="1576.0" curvePoint="false"/>
 <arcpath id="012" x="2925.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9564.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="9561.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="9564.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="9564.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9564.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="9564.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="9564.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="9564.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9564.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="9564.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="9564.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="9564.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9564.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9567.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10326.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10326.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11621.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11621.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9564.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="9561.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="9546.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="9546.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11144.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11144.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11621.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11624.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11346.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11340.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11144.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11144.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11340.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11340.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3051.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3042.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1825.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1825.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11334.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="11340.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11340.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11340.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11206.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11206.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11235.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11244.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11340.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11334.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="1825.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="1825.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="3042.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="3051.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9564.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="9567.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10584.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10584.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10584.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="10584.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="10584.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="10584.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10584.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="10584.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="10584.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="10584.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10584.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10587.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10866.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10866.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11787.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11784.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10584.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="10581.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="10166.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="10166.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="11374.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="11374.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11784.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11778.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11127.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11124.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11374.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11371.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11121.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11124.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1829.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="11121.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="11124.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11124.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11127.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11246.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11246.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11241.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11244.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11124.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11121.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1829.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1823.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11784.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11790.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11820.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11814.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11374.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11377.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11814.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11814.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3051.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3048.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2125.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2125.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11808.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="11814.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11814.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11814.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11286.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11286.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11247.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11244.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11814.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11808.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="2125.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="2125.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="3048.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="3051.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11244.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="11241.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="11127.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="11124.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1826.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="11121.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="11124.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11124.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11124.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="11124.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="11124.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11124.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11121.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1826.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1823.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11244.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="11247.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="11824.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="11824.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1931.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="11818.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="11824.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11824.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11830.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="14104.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="14104.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="14104.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="14104.0" y="1922.0" curvePoint="false"/>
 <arcpath id="006" x="14104.0" y="1866.0" curvePoint="false"/>
 <arcpath id="007" x="14104.0" y="1812.0" curvePoint="false"/>
 <arcpath id="008" x="14104.0" y="1756.0" curvePoint="false"/>
 <arcpath id="009" x="14104.0" y="1702.0" curvePoint="false"/>
 <arcpath id="010" x="14104.0" y="1646.0" curvePoint="false"/>
 <arcpath id="011" x="14104.0" y="1592.0" curvePoint="false"/>
 <arcpath id="012" x="14104.0" y="1536.0" curvePoint="false"/>
 <arcpath id="013" x="14104.0" y="1482.0" curvePoint="false"/>
 <arcpath id="014" x="14104.0" y="1426.0" curvePoint="false"/>
 <arcpath id="015" x="14104.0" y="1372.0" curvePoint="false"/>
 <arcpath id="016" x="14104.0" y="1316.0" curvePoint="false"/>
 <arcpath id="017" x="14104.0" y="1262.0" curvePoint="false"/>
 <arcpath id="018" x="14104.0" y="1206.0" curvePoint="false"/>
 <arcpath id="019" x="14104.0" y="1152.0" curvePoint="false"/>
 <arcpath id="020" x="14104.0" y="1096.0" curvePoint="false"/>
 <arcpath id="021" x="14104.0" y="1042.0" curvePoint="false"/>
 <arcpath id="022" x="10490.0" y="986.0" curvePoint="false"/>
 <arcpath id="023" x="10484.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11824.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="11818.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="2665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="2665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="004" x="1931.0" y="1976.0" curvePoint="false"/>
 <arcpath id="005" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11124.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="11124.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="11121.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="11124.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9424.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="9424.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="9406.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="9406.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="9406.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="9406.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="9406.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="9406.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="9406.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="9406.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="9406.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="9406.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="9406.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="9406.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="10706.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="10706.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="10706.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="10706.0" y="1866.0" curvePoint="false"/>
 <arcpath id="018" x="11146.0" y="1922.0" curvePoint="false"/>
 <arcpath id="019" x="11146.0" y="1976.0" curvePoint="false"/>
 <arcpath id="020" x="11146.0" y="2032.0" curvePoint="false"/>
 <arcpath id="021" x="11146.0" y="2086.0" curvePoint="false"/>
 <arcpath id="022" x="11287.0" y="2142.0" curvePoint="false"/>
 <arcpath id="023" x="11287.0" y="2196.0" curvePoint="false"/>
 <arcpath id="024" x="11245.0" y="2252.0" curvePoint="false"/>
 <arcpath id="025" x="11245.0" y="2306.0" curvePoint="false"/>
 <arcpath id="026" x="11127.0" y="2362.0" curvePoint="false"/>
 <arcpath id="027" x="11124.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11124.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="11124.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="12012.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="12024.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11424.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11430.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="12004.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="12004.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12004.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="12004.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="12230.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="12230.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12230.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="12230.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="12004.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="12004.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12004.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="12007.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="12301.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="12301.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="12346.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="12346.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="12346.0" y="1104.0" curvePoint="false"/>
 <arcpath id="007" x="11156.0" y="1104.0" curvePoint="false"/>
 <arcpath id="008" x="11156.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="11156.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="11866.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="11866.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="12098.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="12104.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12004.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="12001.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11984.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11984.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12108.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="12407.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="12404.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11984.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11984.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="12336.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="12336.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="12336.0" y="1100.0" curvePoint="false"/>
 <arcpath id="005" x="11146.0" y="1100.0" curvePoint="false"/>
 <arcpath id="006" x="11146.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="11146.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="11826.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="11826.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="11826.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="11826.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="12401.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="12404.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4682.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4685.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="12401.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="12404.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12404.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="12407.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="11966.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="11966.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="12146.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="12146.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="12146.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="12146.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11706.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11706.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="11966.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="11966.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="11994.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="11994.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="11966.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="11966.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="11966.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="11966.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="12021.6" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="12024.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12404.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="12401.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4685.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4682.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11424.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11424.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="10544.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="10544.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10544.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="10544.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10544.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10544.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10544.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10544.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="10544.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="10544.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10544.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10547.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11321.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11324.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10544.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10541.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10637.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10637.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11324.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11324.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11447.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11444.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10637.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10637.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11441.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11444.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1729.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1737.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1737.0" y="1564.0" curvePoint="false"/>
 <arcpath id="003" x="10789.0" y="1564.0" curvePoint="false"/>
 <arcpath id="004" x="10789.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="10789.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="10824.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="10824.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="10782.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="10782.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="9946.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="9946.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="11441.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="11444.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11444.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11447.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="12364.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="12364.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11444.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11441.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="9946.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="9946.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="10782.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="10782.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10824.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10824.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10789.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10789.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="10789.0" y="1564.0" curvePoint="false"/>
 <arcpath id="011" x="1737.0" y="1564.0" curvePoint="false"/>
 <arcpath id="012" x="1737.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="1729.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12364.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="12364.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="11964.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="11964.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11964.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11961.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12104.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11964.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="11967.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12744.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12744.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12112.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="12741.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="12744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12744.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12744.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="12747.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="12744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4682.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4691.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="12741.0" y="1536.0" curvePoint="false"/>
 <arcpath id="003" x="12744.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12744.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="12747.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="12526.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="12526.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="12226.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="12226.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="12226.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="12226.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="11766.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="11766.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="12006.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="12006.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="12006.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="12006.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="12006.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="12006.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="12006.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="12006.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="12026.4" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="12024.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12744.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="12741.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4691.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4682.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13364.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="13355.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="11346.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="11346.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="11424.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="11424.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2563.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2563.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="11421.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="11424.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11424.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11427.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11446.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11446.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="11780.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="11780.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11424.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11421.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2563.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2563.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11780.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="11780.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11344.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11344.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11344.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11347.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11679.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11679.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11344.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11341.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11344.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11344.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11679.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11682.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11347.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11344.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11344.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11344.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11341.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11344.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2931.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="2931.0" y="1580.0" curvePoint="false"/>
 <arcpath id="003" x="11726.0" y="1580.0" curvePoint="false"/>
 <arcpath id="004" x="11726.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="11726.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="11782.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="11782.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="11626.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="11626.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="11136.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="11136.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="11733.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="11733.0" y="1042.0" curvePoint="false"/>
 <arcpath id="014" x="11508.0" y="986.0" curvePoint="false"/>
 <arcpath id="015" x="11508.0" y="932.0" curvePoint="false"/>
 <arcpath id="016" x="11341.0" y="876.0" curvePoint="false"/>
 <arcpath id="017" x="11344.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11344.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11347.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11536.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11536.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11344.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11341.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11508.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11508.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="11733.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="11733.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="11136.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="11136.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="11626.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="11626.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="11782.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="11782.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="11726.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="11726.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="11726.0" y="1580.0" curvePoint="false"/>
 <arcpath id="015" x="2931.0" y="1580.0" curvePoint="false"/>
 <arcpath id="016" x="2931.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="2919.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11536.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11536.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="11761.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="11761.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11761.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11758.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10226.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10226.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="10802.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="10802.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10844.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10844.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10809.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10809.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="10826.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="10826.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="11781.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="11784.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11761.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="11764.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="11844.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="11844.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11784.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11784.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="11552.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="11549.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11844.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11841.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="10166.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="10166.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="10166.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="10166.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="10166.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="10166.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="10206.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="10206.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="11593.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="11593.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="11546.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="11549.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1835.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="11546.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="11549.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11549.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11552.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="11566.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="11566.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="11566.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="11566.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="11466.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="11466.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="11466.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="11466.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="11466.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="11466.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="12016.8" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="12024.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11549.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="11546.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1835.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1823.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11784.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="11796.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="12764.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="12764.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11844.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="11847.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="14006.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="14006.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="14075.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="14075.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="14094.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="14094.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="14006.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="14006.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="12726.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="12726.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="12770.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="12764.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3051.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3060.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4506.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4506.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="12758.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="12764.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12764.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12764.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="12746.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="12746.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="12106.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="12106.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="12106.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="12106.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="12106.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="12106.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="12106.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="12106.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="12036.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="12024.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12764.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12758.0" y="1812.0" curvePoint="false"/>
 <arcpath id="002" x="4506.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="4506.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="3060.0" y="1646.0" curvePoint="false"/>
 <arcpath id="005" x="3051.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13364.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="13367.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="12986.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="12986.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="13004.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="13004.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4303.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4303.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="13001.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="13004.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13004.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="13007.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11486.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11486.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="12122.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="12122.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13004.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="13001.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="4303.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="4303.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12122.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="12122.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11665.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11665.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11665.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11662.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11246.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11246.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="11246.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="11246.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="11327.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="11324.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11665.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11668.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11888.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11888.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11324.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11330.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="12030.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="12033.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11888.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11888.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11706.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11706.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="11839.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="11839.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="12036.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="12033.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1729.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1741.0" y="1592.0" curvePoint="false"/>
 <arcpath id="002" x="1741.0" y="1568.0" curvePoint="false"/>
 <arcpath id="003" x="10799.0" y="1568.0" curvePoint="false"/>
 <arcpath id="004" x="10799.0" y="1536.0" curvePoint="false"/>
 <arcpath id="005" x="10799.0" y="1482.0" curvePoint="false"/>
 <arcpath id="006" x="10834.0" y="1426.0" curvePoint="false"/>
 <arcpath id="007" x="10834.0" y="1372.0" curvePoint="false"/>
 <arcpath id="008" x="10792.0" y="1316.0" curvePoint="false"/>
 <arcpath id="009" x="10792.0" y="1262.0" curvePoint="false"/>
 <arcpath id="010" x="10186.0" y="1206.0" curvePoint="false"/>
 <arcpath id="011" x="10186.0" y="1152.0" curvePoint="false"/>
 <arcpath id="012" x="12030.0" y="1096.0" curvePoint="false"/>
 <arcpath id="013" x="12033.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12033.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="12036.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="13404.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="13404.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12033.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="12030.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="10186.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="10186.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="10792.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="10792.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10834.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10834.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10799.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10799.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="10799.0" y="1568.0" curvePoint="false"/>
 <arcpath id="011" x="1741.0" y="1568.0" curvePoint="false"/>
 <arcpath id="012" x="1741.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="1729.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13404.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="13404.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="12924.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="12924.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12924.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="12921.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="12110.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="12104.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12924.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="12927.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="13744.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="13744.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12104.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="12116.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="13784.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="13784.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13744.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="13744.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="13790.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="13784.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4442.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4448.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="5185.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="5185.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="5185.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="5185.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="5185.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="5185.0" y="766.0" curvePoint="false"/>
 <arcpath id="008" x="5185.0" y="822.0" curvePoint="false"/>
 <arcpath id="009" x="5185.0" y="876.0" curvePoint="false"/>
 <arcpath id="010" x="5185.0" y="932.0" curvePoint="false"/>
 <arcpath id="011" x="5185.0" y="986.0" curvePoint="false"/>
 <arcpath id="012" x="5185.0" y="1042.0" curvePoint="false"/>
 <arcpath id="013" x="5185.0" y="1096.0" curvePoint="false"/>
 <arcpath id="014" x="5185.0" y="1152.0" curvePoint="false"/>
 <arcpath id="015" x="5185.0" y="1206.0" curvePoint="false"/>
 <arcpath id="016" x="4705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="017" x="4705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="018" x="4705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="019" x="4705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="020" x="13778.0" y="1482.0" curvePoint="false"/>
 <arcpath id="021" x="13784.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13784.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="13784.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="13766.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="13766.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="12686.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="12686.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="12686.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="12686.0" y="1866.0" curvePoint="false"/>
 <arcpath id="008" x="12686.0" y="1922.0" curvePoint="false"/>
 <arcpath id="009" x="12686.0" y="1976.0" curvePoint="false"/>
 <arcpath id="010" x="12046.0" y="2032.0" curvePoint="false"/>
 <arcpath id="011" x="12046.0" y="2086.0" curvePoint="false"/>
 <arcpath id="012" x="12046.0" y="2142.0" curvePoint="false"/>
 <arcpath id="013" x="12046.0" y="2196.0" curvePoint="false"/>
 <arcpath id="014" x="12046.0" y="2252.0" curvePoint="false"/>
 <arcpath id="015" x="12046.0" y="2306.0" curvePoint="false"/>
 <arcpath id="016" x="12046.0" y="2362.0" curvePoint="false"/>
 <arcpath id="017" x="12046.0" y="2416.0" curvePoint="false"/>
 <arcpath id="018" x="12031.2" y="2472.0" curvePoint="false"/>
 <arcpath id="019" x="12024.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13784.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="13778.0" y="1482.0" curvePoint="false"/>
 <arcpath id="002" x="4705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="003" x="4705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="004" x="4705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="005" x="4705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="006" x="5185.0" y="1206.0" curvePoint="false"/>
 <arcpath id="007" x="5185.0" y="1152.0" curvePoint="false"/>
 <arcpath id="008" x="5185.0" y="1096.0" curvePoint="false"/>
 <arcpath id="009" x="5185.0" y="1042.0" curvePoint="false"/>
 <arcpath id="010" x="5185.0" y="986.0" curvePoint="false"/>
 <arcpath id="011" x="5185.0" y="932.0" curvePoint="false"/>
 <arcpath id="012" x="5185.0" y="876.0" curvePoint="false"/>
 <arcpath id="013" x="5185.0" y="822.0" curvePoint="false"/>
 <arcpath id="014" x="5185.0" y="766.0" curvePoint="false"/>
 <arcpath id="015" x="5185.0" y="712.0" curvePoint="false"/>
 <arcpath id="016" x="5185.0" y="656.0" curvePoint="false"/>
 <arcpath id="017" x="5185.0" y="602.0" curvePoint="false"/>
 <arcpath id="018" x="5185.0" y="546.0" curvePoint="false"/>
 <arcpath id="019" x="5185.0" y="492.0" curvePoint="false"/>
 <arcpath id="020" x="4448.0" y="436.0" curvePoint="false"/>
 <arcpath id="021" x="4442.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12024.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="12021.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="11267.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="11264.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1823.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1820.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="11261.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="11264.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11264.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11264.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="11264.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="11264.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11264.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="11261.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1820.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1823.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12024.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="12027.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="12144.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="12144.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1934.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1937.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2885.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2885.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2885.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2885.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="2885.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="2885.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="2885.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="2885.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="2885.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="2885.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="12138.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="12144.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12144.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="12150.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="14114.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="14114.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="14114.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="14114.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="14114.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="14114.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="14114.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="14114.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="14114.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="14114.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="14114.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="14114.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="14114.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="14114.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="14114.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="14114.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="14114.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="14114.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="14114.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="14114.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="14114.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="14114.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="14114.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="14114.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="14114.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="14114.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="14114.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="14114.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="14114.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="14114.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="14114.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="14114.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="14114.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="14114.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="14114.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="14114.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="14114.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="14114.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="14114.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="14114.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="14114.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="14114.0" y="272.0" curvePoint="false"/>
 <arcpath id="044" x="14114.0" y="216.0" curvePoint="false"/>
 <arcpath id="045" x="14114.0" y="162.0" curvePoint="false"/>
 <arcpath id="046" x="13373.0" y="106.0" curvePoint="false"/>
 <arcpath id="047" x="13364.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12144.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="12138.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2885.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="2885.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="2885.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="2885.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="2885.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="2885.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="2885.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="2885.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="2885.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="2885.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1937.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1934.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11264.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="11264.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="9507.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="9504.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9304.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="9304.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="9286.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="9286.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="9286.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="9286.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="9286.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="9286.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="9286.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="9286.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="9286.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="9286.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="9286.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="9286.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="9286.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="9286.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="9286.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="9286.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="9286.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="9286.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="9286.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="9286.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="9286.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="9286.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="9286.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="9286.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="9286.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="9286.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="9286.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="9286.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="9286.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="9286.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="9286.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="9286.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="9286.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="9286.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="9286.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="9286.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="9286.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="9286.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="9286.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="9286.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="9286.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="9286.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="9286.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="9286.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="9286.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="9286.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="9286.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="9286.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="9501.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="9504.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to plan.done" source="BallInterception.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9504.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="9504.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="9504.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="9504.0" y="2935.0" curvePoint="false"/>
</arc>
</net>
</pnml>
